// filter_lastresort: the MeshLab 2020.09 filter plugin (MeshFilterInterface).
// This file and filter_lastresort.cpp are the only ones that use MeshLab's API;
// the work is in lastresort_filters.h. A port to MeshLab 2022+ (FilterPlugin,
// applyFilter returning a map, MLException) is a change to these two files.
#pragma once

#include <common/interfaces.h>

class FilterLastResortPlugin : public QObject, public MeshFilterInterface {
  Q_OBJECT
  MESHLAB_PLUGIN_IID_EXPORTER(MESH_FILTER_INTERFACE_IID)
  Q_INTERFACES(MeshFilterInterface)

 public:
  enum { FP_SELECT_MISSING, FP_SELECT_LOW_QUALITY, FP_RECOVER, FP_IMPROVE };

  FilterLastResortPlugin();

  QString pluginName() const override;
  QString filterName(FilterIDType filter) const override;
  QString filterInfo(FilterIDType filter) const override;
  FilterClass getClass(QAction* a) override;
  FILTER_ARITY filterArity(QAction* a) const override;
  int getPreConditions(QAction* a) const override;
  int postCondition(QAction* a) const override;
  void initParameterSet(QAction* a, MeshDocument& md, RichParameterList& par) override;
  bool applyFilter(QAction* a, MeshDocument& md, const RichParameterList& par, vcg::CallBackPos* cb) override;
};

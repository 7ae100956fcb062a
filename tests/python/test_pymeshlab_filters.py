"""The pymeshlab filters with real pymeshlab: selections and layers agree with the core."""
import numpy as np
import pymeshlab
import pytest

import lastresort
import lastresort.pymeshlab as lrm


@pytest.fixture
def surface_and_tets(samples):
    ms = pymeshlab.MeshSet()
    ms.load_new_mesh(str(samples / "folded_sphere_small.ply"))
    points = ms.current_mesh().vertex_matrix()
    return ms, lastresort.TetMesh(points, lastresort.delaunay(points))



def test_missing_faces_selected_on_the_surface_layer(surface_and_tets):
    ms, tetmesh = surface_and_tets
    surface = ms.current_mesh().face_matrix()
    expected = lastresort.missing_faces(tetmesh.tets, surface)
    found = lrm.compute_selection_missing_boundary_faces(ms, tetmesh)
    m = ms.current_mesh()
    assert found["missing_faces"] == len(expected) > 0
    assert np.array_equal(np.flatnonzero(m.face_selection_array()), expected)
    assert np.array_equal(np.flatnonzero(m.vertex_selection_array()), np.unique(surface[expected]))


def test_low_quality_layer_and_touched_vertices(surface_and_tets):
    ms, tetmesh = surface_and_tets
    surface_id = ms.current_mesh_id()
    quality = lastresort.tet_quality(tetmesh.points, tetmesh.tets)
    result = lrm.compute_selection_low_quality_tetrahedra(ms, tetmesh, threshold=0.05)
    poor = np.flatnonzero(quality <= 0.05)
    assert result["count"] == len(poor) > 0 and np.array_equal(result["low_quality_tets"], poor)
    layer = ms.mesh(ms.mesh_number() - 1)
    assert layer.label() == lrm.LAYER_LOW_QUALITY
    assert layer.face_number() == 4 * len(poor)
    assert layer.selected_face_number() == 4 * len(poor)
    assert np.allclose(np.sort(layer.face_scalar_array()), np.sort(np.repeat(quality[poor], 4)))
    assert ms.current_mesh_id() == surface_id
    touched = np.flatnonzero(ms.current_mesh().vertex_selection_array())
    assert np.array_equal(touched, np.intersect1d(np.arange(len(tetmesh.points)), tetmesh.tets[poor]))


def test_recovery_filter_returns_mesh_report_and_layers(surface_and_tets):
    ms, tetmesh = surface_and_tets
    surface = ms.current_mesh().face_matrix()
    before = ms.mesh_number()
    recovered, report = lrm.meshing_tetrahedral_boundary_recovery(ms, tetmesh)
    assert report["missing_faces_after"] == 0 and report["valid"]
    assert lastresort.validate(recovered.points, recovered.tets, surface).valid
    assert ms.mesh_number() == before + 2
    labels = [ms.mesh(i).label() for i in range(ms.mesh_number())]
    assert labels[-2:] == [lrm.LAYER_BOUNDARY_BEFORE, lrm.LAYER_BOUNDARY_AFTER]
    after_layer = ms.mesh(ms.mesh_number() - 1)
    assert after_layer.face_number() == len(surface)  # the boundary is exactly the surface
    assert ms.current_mesh().selected_face_number() == 0


def test_recovery_filter_out_of_time_selects_the_faces_left(surface_and_tets):
    """A budget too small for any search: the mesh comes back with what was done, and the
    faces left are those reported (reason "budget") and those selected."""
    ms, tetmesh = surface_and_tets
    surface = ms.current_mesh().face_matrix()
    recovered, report = lrm.meshing_tetrahedral_boundary_recovery(ms, tetmesh, time_budget=1e-9)
    left = lastresort.missing_faces(recovered.tets, surface)
    assert report["missing_faces_after"] == len(left) > 0
    assert sorted(u["index"] for u in report["unrecovered"]) == sorted(left.tolist())
    assert {u["reason"] for u in report["unrecovered"]} == {"budget"}
    assert np.array_equal(np.flatnonzero(ms.current_mesh().face_selection_array()), np.sort(left))


def test_filters_give_the_same_mesh_on_one_thread(surface_and_tets):
    ms, tetmesh = surface_and_tets
    one, _ = lrm.meshing_tetrahedral_boundary_recovery(ms, tetmesh, threads=1, improve=True)
    every, _ = lrm.meshing_tetrahedral_boundary_recovery(ms, tetmesh, threads=0, improve=True)
    assert np.array_equal(one.tets, every.tets)
    better_one, _ = lrm.meshing_tetrahedral_quality_improvement(ms, one, threads=1)
    better_every, _ = lrm.meshing_tetrahedral_quality_improvement(ms, one, threads=0)
    assert np.array_equal(better_one.tets, better_every.tets)


def test_unmatched_vertices_raise_and_stay_selected(surface_and_tets):
    ms, tetmesh = surface_and_tets
    moved = tetmesh.points.copy()
    moved[[3, 9]] += 1e-7
    with pytest.raises(lastresort.UnmatchedVertexError) as info:
        lrm.compute_selection_missing_boundary_faces(ms, lastresort.TetMesh(moved, tetmesh.tets))
    assert info.value.elements == [(3,), (9,)]
    assert np.flatnonzero(ms.current_mesh().vertex_selection_array()).tolist() == [3, 9]


def test_install_binds_filters_as_meshset_methods(surface_and_tets):
    ms, tetmesh = surface_and_tets
    lrm.install()
    found = ms.compute_selection_missing_boundary_faces(tetmesh=tetmesh)
    assert ms.current_mesh().selected_face_number() == found["missing_faces"]


def test_generate_boundary_surface_layer(surface_and_tets):
    ms, tetmesh = surface_and_tets
    faces, _ = lastresort.boundary_faces(tetmesh.tets)
    lrm.generate_tetrahedral_boundary_surface(ms, tetmesh)
    assert ms.current_mesh().face_number() == len(faces)
    assert ms.current_mesh().has_face_scalar()


def test_quality_improvement_filter(surface_and_tets):
    ms, tetmesh = surface_and_tets
    surface = ms.current_mesh().face_matrix()
    recovered, _ = lrm.meshing_tetrahedral_boundary_recovery(ms, tetmesh)
    ms.set_current_mesh(0)
    improved, report = lrm.meshing_tetrahedral_quality_improvement(ms, recovered, threshold=0.3)
    assert report["valid"] and report["quality_after"]["min"] > report["quality_before"]["min"]
    assert lastresort.validate(improved.points, improved.tets, surface, improved.materials).valid
    # MeshLab suffixes a repeated layer name with "(1)": the recovery added the first pair.
    labels = [ms.mesh(i).label() for i in range(ms.mesh_number())]
    expected = [lrm.LAYER_BOUNDARY_BEFORE, lrm.LAYER_BOUNDARY_AFTER, lrm.LAYER_LOW_QUALITY]
    assert all(label.startswith(name) for label, name in zip(labels[-3:], expected))
    poor = np.flatnonzero(lastresort.tet_quality(improved.points, improved.tets) <= 0.3)
    assert ms.mesh(ms.mesh_number() - 1).face_number() == 4 * len(poor)
    assert ms.current_mesh_id() == 0


def test_recovery_filter_with_improvement_is_recovery_then_improvement_filter(surface_and_tets):
    ms, tetmesh = surface_and_tets
    both, report = lrm.meshing_tetrahedral_boundary_recovery(ms, tetmesh, improve=True,
                                                             improve_threshold=0.3)
    ms.set_current_mesh(0)
    recovered, _ = lrm.meshing_tetrahedral_boundary_recovery(ms, tetmesh)
    ms.set_current_mesh(0)
    improved, improvement = lrm.meshing_tetrahedral_quality_improvement(ms, recovered, threshold=0.3)
    assert np.array_equal(both.tets, improved.tets) and np.array_equal(both.materials, improved.materials)
    assert report["improvement"]["improved_elements"] == improvement["improved_elements"] > 0
    assert report["quality_after"] == improvement["quality_after"] and report["valid"]

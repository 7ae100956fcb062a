#include "internal/flips.h"

#include <algorithm>
#include <limits>

#include "internal/cavity_geometry.h"
#include "lastresort/predicates.h"

namespace lastresort::internal {
namespace {

int orient(const WorkMesh& m, Index a, Index b, Index c, Index d) {
  return orient3d(m.point(a), m.point(b), m.point(c), m.point(d));
}

}  // namespace

bool flip23(const WorkMesh& mesh, Index t, int i, Flip& flip) {
  const Index u = mesh.adjacent[t][i];
  if (u < 0) return false;
  const Tet& tt = mesh.tets[t];
  const Index a = tt[i];
  const Index f[3] = {tt[kTetFaces[i][0]], tt[kTetFaces[i][1]], tt[kTetFaces[i][2]]};
  Index b = -1;
  for (Index v : mesh.tets[u])
    if (v != f[0] && v != f[1] && v != f[2]) b = v;
  // The shared face, outward from t, has a behind it and b beyond it; the tet
  // on each of its edges (f_k, f_k+1) with a and b in that order is positive
  // exactly when the segment ab passes on the inner side of that edge.
  for (int k = 0; k < 3; ++k) {
    const Tet n{f[k], f[(k + 1) % 3], a, b};
    if (orient(mesh, n[0], n[1], n[2], n[3]) <= 0) return false;
    flip.new_tets[k] = n;
  }
  flip.new_count = 3;
  flip.old_tets = {std::min(t, u), std::max(t, u), -1};
  flip.old_count = 2;
  return true;
}

bool flip23_for_edge(const WorkMesh& mesh, Index a, Index b, Flip& flip) {
  for (Index t : mesh.vertex_tets[a]) {
    const Tet& tt = mesh.tets[t];
    if (tet_has(tt, b)) continue;  // ab is already an edge
    const int i = static_cast<int>(std::find(tt.begin(), tt.end(), a) - tt.begin());
    const Index u = mesh.adjacent[t][i];
    if (u >= 0 && tet_has(mesh.tets[u], b) && flip23(mesh, t, i, flip)) return true;
  }
  return false;
}

bool flip32(const WorkMesh& mesh, Index x, Index y, Flip& flip) {
  Index ring[6];
  int tets = 0, count = 0;
  for (Index t : mesh.vertex_tets[x]) {
    const Tet& tt = mesh.tets[t];
    if (!tet_has(tt, y)) continue;
    if (tets == 3) return false;
    flip.old_tets[tets++] = t;
    for (Index v : tt)
      if (v != x && v != y && std::find(ring, ring + count, v) == ring + count) {
        if (count == 3) return false;  // an open fan (the edge is on the boundary)
        ring[count++] = v;
      }
  }
  if (tets != 3 || count != 3) return false;
  const Index p = ring[0], q = ring[1], r = ring[2];
  const int sx = orient(mesh, p, q, r, x), sy = orient(mesh, p, q, r, y);
  if (sx == 0 || sy != -sx) return false;
  // xy crosses the triangle's open interior: the three tets around it cover
  // exactly the two on it.
  const int s = orient(mesh, x, y, p, q);
  if (s == 0 || orient(mesh, x, y, q, r) != s || orient(mesh, x, y, r, p) != s) return false;
  flip.new_tets[0] = sx > 0 ? Tet{p, q, r, x} : Tet{q, p, r, x};
  flip.new_tets[1] = sy > 0 ? Tet{p, q, r, y} : Tet{q, p, r, y};
  flip.new_count = 2;
  std::sort(flip.old_tets.begin(), flip.old_tets.end());
  flip.old_count = 3;
  return true;
}

double worst_fill_quality(const WorkMesh& mesh, const Flip& flip, QualityMeasure measure) {
  double worst = std::numeric_limits<double>::infinity();
  for (int k = 0; k < flip.new_count; ++k) {
    const Tet& t = flip.new_tets[k];
    worst = std::min(worst, fill_quality(tet_quality(mesh.point(t[0]), mesh.point(t[1]),
                                                     mesh.point(t[2]), mesh.point(t[3]), measure)));
  }
  return worst;
}

Cavity flip_cavity(CavityBuilder& builder, const Flip& flip) {
  builder.clear();
  for (int k = 0; k < flip.old_count; ++k) builder.add(flip.old_tets[k]);
  return builder.extract();
}

}  // namespace lastresort::internal

#include "internal/recovery_hull.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "lastresort/predicates.h"
#include "lastresort/tet_mesh.h"

namespace lastresort::internal {

BoundaryTopology boundary_topology(const WorkMesh& mesh) {
  BoundaryTopology b;
  for (Index t = 0; t < static_cast<Index>(mesh.tets.size()); ++t) {
    if (!mesh.alive(t)) continue;
    for (int i = 0; i < 4; ++i) {
      if (mesh.adjacent[t][i] >= 0) continue;
      const Tet& tt = mesh.tets[t];
      b.faces.push_back({tt[kTetFaces[i][0]], tt[kTetFaces[i][1]], tt[kTetFaces[i][2]]});
      b.refs.push_back({t, i});
    }
  }
  // Sorted edges packed into one integer, so the sort compares integers.
  struct EdgeUse {
    std::uint64_t e;  // sorted edge, a << 32 | b
    Index face;
    int k;
  };
  std::vector<EdgeUse> uses;
  uses.reserve(b.faces.size() * 3);
  for (Index f = 0; f < static_cast<Index>(b.faces.size()); ++f)
    for (int k = 0; k < 3; ++k) {
      const Edge e = sorted_edge(b.faces[f][k], b.faces[f][(k + 1) % 3]);
      uses.push_back({(static_cast<std::uint64_t>(static_cast<std::uint32_t>(e[0])) << 32) |
                          static_cast<std::uint32_t>(e[1]),
                      f, k});
    }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return x.e != y.e ? x.e < y.e : x.face < y.face;
  });
  b.across.assign(b.faces.size(), {-1, -1, -1});
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].e == uses[i].e) ++j;
    if (j - i == 2) {
      b.across[uses[i].face][uses[i].k] = uses[i + 1].face;
      b.across[uses[i + 1].face][uses[i + 1].k] = uses[i].face;
    } else {
      b.closed_two_manifold = false;
    }
    i = j;
  }
  return b;
}

namespace {

Index find_root(std::vector<Index>& parent, Index x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// The vertex of g that is not on the edge shared with f.
Index far_vertex(const Tri& f, const Tri& g) {
  for (Index v : g)
    if (v != f[0] && v != f[1] && v != f[2]) return v;
  return -1;
}

}  // namespace

bool boundary_is_convex(const WorkMesh& mesh, const BoundaryTopology& b) {
  if (b.faces.empty() || !b.closed_two_manifold) return false;
  std::vector<Index> parent(b.faces.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (Index f = 0; f < static_cast<Index>(b.faces.size()); ++f) {
    const Tri& tf = b.faces[f];
    for (int k = 0; k < 3; ++k) {
      Index g = b.across[f][k];
      Index d = far_vertex(tf, b.faces[g]);
      if (d < 0) return false;
      if (orient3d(mesh.point(tf[0]), mesh.point(tf[1]), mesh.point(tf[2]), mesh.point(d)) > 0)
        return false;  // a reflex edge
      parent[find_root(parent, f)] = find_root(parent, g);
    }
  }
  Index root = find_root(parent, 0);
  for (Index f = 1; f < static_cast<Index>(b.faces.size()); ++f)
    if (find_root(parent, f) != root) return false;
  return true;
}

Index add_hull_pyramids(WorkMesh& mesh, const BoundaryTopology& b) {
  const Index n = static_cast<Index>(b.faces.size());
  std::vector<Index> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (Index f = 0; f < n; ++f) {
    const Tri& tf = b.faces[f];
    for (int k = 0; k < 3; ++k) {
      Index g = b.across[f][k];
      if (g < 0 || g < f) continue;
      Index d = far_vertex(tf, b.faces[g]);
      if (d >= 0 &&
          orient3d(mesh.point(tf[0]), mesh.point(tf[1]), mesh.point(tf[2]), mesh.point(d)) == 0)
        parent[find_root(parent, f)] = find_root(parent, g);
    }
  }
  // Groups in order of their smallest face (deterministic).
  std::vector<std::vector<Index>> groups;
  std::vector<Index> group_of_root(n, -1);
  for (Index f = 0; f < n; ++f) {
    Index r = find_root(parent, f);
    if (group_of_root[r] < 0) {
      group_of_root[r] = static_cast<Index>(groups.size());
      groups.emplace_back();
    }
    groups[group_of_root[r]].push_back(f);
  }
  Index ghosts = 0;
  for (const auto& group : groups) {
    if (group.size() < 2) continue;
    std::vector<Index> verts;
    double normal[3] = {0, 0, 0};
    for (Index f : group) {
      const Tri& t = b.faces[f];
      for (Index v : t) verts.push_back(v);
      const double* p = mesh.point(t[0]);
      const double* q = mesh.point(t[1]);
      const double* r = mesh.point(t[2]);
      double u[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
      double w[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
      normal[0] += u[1] * w[2] - u[2] * w[1];
      normal[1] += u[2] * w[0] - u[0] * w[2];
      normal[2] += u[0] * w[1] - u[1] * w[0];
    }
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    double centre[3] = {0, 0, 0}, lo[3], hi[3];
    for (int a = 0; a < 3; ++a) lo[a] = hi[a] = mesh.point(verts[0])[a];
    for (Index v : verts)
      for (int a = 0; a < 3; ++a) {
        centre[a] += mesh.point(v)[a];
        lo[a] = std::min(lo[a], mesh.point(v)[a]);
        hi[a] = std::max(hi[a], mesh.point(v)[a]);
      }
    double len = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                            (hi[2] - lo[2]) * (hi[2] - lo[2]));
    if (!(len > 0) || !(diag > 0)) continue;
    for (int a = 0; a < 3; ++a) centre[a] /= static_cast<double>(verts.size());
    // The apex must be strictly outside every face of the facet (exact check);
    // lower it until it is.
    Point apex{};
    bool ok = false;
    double h = 0.5 * diag;
    for (int attempt = 0; attempt < 60 && !ok; ++attempt, h *= 0.5) {
      for (int a = 0; a < 3; ++a) apex[a] = centre[a] + h * normal[a] / len;
      ok = true;
      for (Index f : group) {
        const Tri& t = b.faces[f];
        if (orient3d(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]), apex.data()) <= 0) {
          ok = false;
          break;
        }
      }
    }
    if (!ok) continue;
    Index g = mesh.add_point(apex);
    ++ghosts;
    // Cone tets: (a,b,c,g) is positive since g is on the outer side of (a,b,c);
    // its face opposite g (local 3) is glued to the hull tet's face.
    std::vector<Index> cone;
    for (Index f : group) {
      const Tri& t = b.faces[f];
      Index id = mesh.add_tet({t[0], t[1], t[2], g}, -1);
      mesh.adjacent[id][3] = b.refs[f].tet;
      mesh.adjacent[b.refs[f].tet][b.refs[f].local] = id;
      cone.push_back(id);
    }
    // Glue the lateral faces among the cone tets.
    struct Lateral {
      Tri key;
      Index tet;
      int local;
    };
    std::vector<Lateral> lat;
    for (Index id : cone)
      for (int i = 0; i < 3; ++i) {
        const Tet& tt = mesh.tets[id];
        lat.push_back({sorted_face({tt[kTetFaces[i][0]], tt[kTetFaces[i][1]], tt[kTetFaces[i][2]]}),
                       id, i});
      }
    std::sort(lat.begin(), lat.end(), [](const Lateral& x, const Lateral& y) {
      return x.key != y.key ? x.key < y.key : x.tet < y.tet;
    });
    for (std::size_t i = 0; i + 1 < lat.size(); ++i)
      if (lat[i].key == lat[i + 1].key) {
        mesh.adjacent[lat[i].tet][lat[i].local] = lat[i + 1].tet;
        mesh.adjacent[lat[i + 1].tet][lat[i + 1].local] = lat[i].tet;
        ++i;
      }
  }
  return ghosts;
}

}  // namespace lastresort::internal

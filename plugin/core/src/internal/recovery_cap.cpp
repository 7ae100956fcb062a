#include "internal/recovery_cap.h"

#include <algorithm>

#include "internal/recovery_contacts.h"
#include "lastresort/intersections.h"
#include "lastresort/predicates.h"
#include "lastresort/tet_mesh.h"

namespace lastresort::internal {

namespace {

bool boxes_disjoint(const WorkMesh& m, const Tri& t, const Tri& s) {
  for (int a = 0; a < 3; ++a) {
    double tlo = std::min({m.point(t[0])[a], m.point(t[1])[a], m.point(t[2])[a]});
    double thi = std::max({m.point(t[0])[a], m.point(t[1])[a], m.point(t[2])[a]});
    double slo = std::min({m.point(s[0])[a], m.point(s[1])[a], m.point(s[2])[a]});
    double shi = std::max({m.point(s[0])[a], m.point(s[1])[a], m.point(s[2])[a]});
    if (thi < slo || shi < tlo) return true;
  }
  return false;
}

}  // namespace

bool ShellBuilder::crosses(const Tri& t, const Tri& s) const {
  if (boxes_disjoint(mesh_, t, s)) return false;
  int shared = 0;
  for (Index v : t) shared += (v == s[0] || v == s[1] || v == s[2]);
  if (shared == 3) return true;  // the same triangle twice
  const Contact c = triangle_contact(mesh_, t, s);
  // Touching without a shared vertex (a vertex on the other's edge, ...) is
  // not a conforming contact either.
  return c == Contact::crossing || (c == Contact::touching && shared == 0);
}

bool ShellBuilder::usable(const Tri& t) const {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return false;
  const double* a = mesh_.point(t[0]);
  const double* b = mesh_.point(t[1]);
  const double* c = mesh_.point(t[2]);
  if (orient2d_projected(a, b, c, dominant_axis(a, b, c)) == 0) return false;  // collinear
  if (keys_.count(sorted_face(t))) return false;
  for (int k = 0; k < 3; ++k) {
    Index u = t[k], v = t[(k + 1) % 3];
    auto h = half_edges_.find({u, v});
    if (h != half_edges_.end() && h->second > 0) return false;  // orientation clash
    auto e = edges_.find(sorted_edge(u, v));
    if (e != edges_.end() && e->second >= 2) return false;  // would be non-manifold
  }
  return true;
}

void ShellBuilder::insert(const Tri& t, const FaceRef& outside) {
  faces_.push_back(t);
  outside_.push_back(outside);
  keys_.insert(sorted_face(t));
  for (int k = 0; k < 3; ++k) {
    ++half_edges_[{t[k], t[(k + 1) % 3]}];
    ++edges_[sorted_edge(t[k], t[(k + 1) % 3])];
  }
}

bool ShellBuilder::try_add(const Tri& t, const FaceRef& outside, bool check_crossings) {
  if (!usable(t)) return false;
  if (check_crossings)
    for (const Tri& s : faces_)
      if (crosses(t, s)) return false;
  insert(t, outside);
  return true;
}

bool ShellBuilder::try_add_avoiding(const Tri& t, const std::vector<Tri>& obstacles) {
  if (!usable(t)) return false;
  for (const Tri& s : obstacles)
    if (sorted_face(s) != sorted_face(t) && crosses(t, s)) return false;
  return try_add(t, {});
}

bool ShellBuilder::closed() const {
  for (const auto& [e, n] : edges_)
    if (n != 2) return false;
  return !faces_.empty();
}

bool ShellBuilder::stitch_holes(const std::vector<Tri>& obstacles) {
  // The hole runs along each border edge against the direction its face uses it.
  std::map<Index, Index> next;
  for (const auto& [h, n] : half_edges_) {
    if (n == 0 || edges_[sorted_edge(h.first, h.second)] != 1) continue;
    if (!next.emplace(h.second, h.first).second) return false;  // pinched hole
  }
  while (!next.empty()) {
    std::vector<Index> loop{next.begin()->first};
    for (std::size_t guard = 0; guard <= next.size(); ++guard) {
      auto it = next.find(loop.back());
      if (it == next.end()) return false;
      if (it->second == loop.front()) break;
      loop.push_back(it->second);
    }
    if (loop.size() < 3) return false;
    for (Index v : loop) next.erase(v);
    // Ear clipping: each ear (w_i, w_i+1, w_i+2) takes the two hole edges it spans.
    while (loop.size() > 3) {
      bool clipped = false;
      for (std::size_t i = 0; i < loop.size() && !clipped; ++i) {
        const std::size_t n = loop.size();
        Tri ear{loop[i], loop[(i + 1) % n], loop[(i + 2) % n]};
        if (try_add_avoiding(ear, obstacles)) {
          loop.erase(loop.begin() + static_cast<std::ptrdiff_t>((i + 1) % n));
          clipped = true;
        }
      }
      if (!clipped) return false;
    }
    if (!try_add_avoiding({loop[0], loop[1], loop[2]}, obstacles)) return false;
  }
  return closed();
}

}  // namespace lastresort::internal

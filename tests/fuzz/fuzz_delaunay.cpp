// delaunay() on small arbitrary point sets (lattices, duplicates, NaN/inf,
// huge, tiny, subnormal coordinates). Properties: only the documented errors
// (invalid_argument, non_finite, degenerate_input) escape, each naming what it
// should; a result is checked with exact rational arithmetic, independent of
// the core's predicates: every tet positive, faces shared by at most two tets
// with opposite orientations, hull faces supporting, no point strictly inside a
// circumsphere, every distinct point a vertex, duplicates listed exactly.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "fuzz_input.h"
#include "fuzz_oracle.h"
#include "lastresort/delaunay.h"
#include "lastresort/errors.h"
#include "lastresort/tet_mesh.h"
#include "lastresort/validate.h"

using namespace lastresort;

namespace {

bool all_finite(const std::vector<Point>& p) {
  for (const auto& q : p)
    for (double c : q)
      if (!std::isfinite(c)) return false;
  return true;
}

// Whether some 4 of the points span a tet (exact): with p0, a point p1 != p0
// and a point p2 off the line p0p1, some point is off their plane iff any 4 are.
bool spans_3d(const std::vector<Point>& p) {
  const std::size_t n = p.size();
  std::size_t i1 = 1;
  while (i1 < n && p[i1] == p[0]) ++i1;
  if (i1 >= n) return false;
  const auto collinear = [&](const Point& q) {
    mpq_class u[3], v[3];
    for (int k = 0; k < 3; ++k) u[k] = mpq_class(p[i1][k]) - mpq_class(p[0][k]), v[k] = mpq_class(q[k]) - mpq_class(p[0][k]);
    return u[1] * v[2] == u[2] * v[1] && u[2] * v[0] == u[0] * v[2] && u[0] * v[1] == u[1] * v[0];
  };
  std::size_t i2 = 0;
  while (i2 < n && collinear(p[i2])) ++i2;
  if (i2 >= n) return false;
  for (std::size_t i3 = 0; i3 < n; ++i3)
    if (fuzz::exact_orient3d(p[0].data(), p[i1].data(), p[i2].data(), p[i3].data()) != 0) return true;
  return false;
}

// delaunay.cpp scales the input by a power of two into the predicates' exact
// range [2^-100, 2^100]; that is always possible when the nonzero coordinate
// magnitudes span at most 2^199 (within a factor 2 of 2^200 it depends on the
// mantissas), so only wider spans may be refused. Accepted input, of any
// span, is held to the exact oracle.
bool span_may_be_refused(const std::vector<Point>& p) {
  double lo = HUGE_VAL, hi = 0;
  for (const auto& q : p)
    for (double c : q)
      if (c != 0) lo = std::min(lo, std::fabs(c)), hi = std::max(hi, std::fabs(c));
  return hi > 0 && std::ldexp(lo, 199) < hi;
}

void check_result(const std::vector<Point>& p, const DelaunayResult& r) {
  const auto n = static_cast<Index>(p.size());
  // Duplicates: exactly the points equal to an earlier one, paired with the first of them.
  std::map<Point, Index> first;
  std::vector<std::array<Index, 2>> expected;
  for (Index i = 0; i < n; ++i) {
    // -0.0 == 0.0: compare values, not bits (the map orders by <, which agrees).
    Point key = p[i];
    for (double& c : key) c = c + 0.0;
    auto [it, fresh] = first.emplace(key, i);
    if (!fresh) expected.push_back({i, it->second});
  }
  FUZZ_CHECK(r.duplicates == expected, "duplicates: %zu listed, %zu expected", r.duplicates.size(),
             expected.size());
  std::vector<char> is_duplicate(n, 0), used(n, 0);
  for (const auto& d : expected) is_duplicate[d[0]] = 1;

  FUZZ_CHECK(!r.tets.empty(), "no tets for a 3D point set");
  for (const Tet& t : r.tets) {
    for (Index v : t) {
      FUZZ_CHECK(v >= 0 && v < n, "vertex %d out of range", v);
      FUZZ_CHECK(!is_duplicate[v], "duplicate point %d used as a vertex", v);
      used[v] = 1;
    }
  }
  for (const Tet& t : r.tets) {
    FUZZ_CHECK(fuzz::exact_orient3d(p[t[0]].data(), p[t[1]].data(), p[t[2]].data(), p[t[3]].data()) > 0,
               "tet (%d,%d,%d,%d) not positive (exact)", t[0], t[1], t[2], t[3]);
  }
  for (Index i = 0; i < n; ++i)
    FUZZ_CHECK(used[i] || is_duplicate[i], "distinct point %d is not a vertex", i);

  // Conformity: each face in at most two tets, with opposite orientations.
  const ConformityReport conformity = check_conformity(r.tets, n);
  FUZZ_CHECK(conformity.ok(), "non-conforming: %zu overshared, %zu misoriented faces",
             conformity.overshared_faces.size(), conformity.misoriented_faces.size());
  // Hull: no point strictly outside any boundary face (so the union is convex
  // and, with every point a vertex, the convex hull).
  for (const BoundaryFace& f : boundary_faces(r.tets))
    for (Index i = 0; i < n; ++i)
      FUZZ_CHECK(fuzz::exact_orient3d(p[f.vertices[0]].data(), p[f.vertices[1]].data(),
                                      p[f.vertices[2]].data(), p[i].data()) <= 0,
                 "point %d outside boundary face (%d,%d,%d)", i, f.vertices[0], f.vertices[1],
                 f.vertices[2]);
  // Empty circumspheres, checked across each interior face (the Delaunay
  // lemma: locally Delaunay everywhere in a triangulation of the hull means
  // Delaunay). Non-strict: cospherical ties are broken symbolically.
  const auto adjacency = face_adjacency(r.tets);
  for (std::size_t t = 0; t < r.tets.size(); ++t)
    for (int i = 0; i < 4; ++i) {
      const Index other = adjacency[t][i];
      if (other < 0 || other < static_cast<Index>(t)) continue;
      const Tet& a = r.tets[t];
      const Tet& b = r.tets[other];
      Index apex = -1;
      for (Index v : b)
        if (std::find(a.begin(), a.end(), v) == a.end()) apex = v;
      FUZZ_CHECK(apex >= 0, "neighbouring tets %zu and %d have the same vertices", t, other);
      FUZZ_CHECK(fuzz::exact_insphere(p[a[0]].data(), p[a[1]].data(), p[a[2]].data(), p[a[3]].data(),
                                      p[apex].data()) <= 0,
                 "point %d strictly inside the circumsphere of (%d,%d,%d,%d)", apex, a[0], a[1], a[2], a[3]);
    }
  // The core's own validator must agree (in its documented range it is exact).
  if (fuzz::in_predicate_range(p))
    FUZZ_CHECK(validate(view(p), r.tets, {}).valid(), "validate() rejects a correct triangulation");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Bytes in(data, size);
  const std::uint8_t options = in.byte();
  const std::vector<Point> p = fuzz::points(in, 0, 24, fuzz::Range::full);
  fuzz::maybe_print(p);
  DelaunayOptions opt;
  opt.seed = options % 4;
  DelaunayResult r;
  try {
    r = delaunay(view(p), opt);
  } catch (const Error& e) {
    fuzz::check_error(e, "delaunay");
    switch (e.code()) {
      case ErrorCode::invalid_argument:
        FUZZ_CHECK(p.size() < 4 || (all_finite(p) && span_may_be_refused(p) && e.elements().size() == 2),
                   "invalid_argument for %zu points: %s", p.size(), e.what());
        break;
      case ErrorCode::non_finite: {
        FUZZ_CHECK(!all_finite(p), "non_finite for finite points");
        FUZZ_CHECK(e.element_kind() == ElementKind::vertex && !e.elements().empty(), "no vertex named");
        for (const auto& el : e.elements()) {
          FUZZ_CHECK(el.size() == 1 && el[0] >= 0 && el[0] < static_cast<Index>(p.size()), "bad element");
          const Point& q = p[el[0]];
          FUZZ_CHECK(!(std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2])),
                     "finite point %d named non-finite", el[0]);
        }
        break;
      }
      case ErrorCode::degenerate_input:
        FUZZ_CHECK(p.size() >= 4 && all_finite(p) && !spans_3d(p),
                   "degenerate_input for a point set spanning 3D: %s", e.what());
        break;
      default:
        FUZZ_CHECK(false, "undocumented error %s: %s", to_string(e.code()), e.what());
    }
    return 0;
  }
  FUZZ_CHECK(p.size() >= 4 && all_finite(p),
             "delaunay accepted %zu points (finite: %d)", p.size(), int(all_finite(p)));
  check_result(p, r);
  return 0;
}

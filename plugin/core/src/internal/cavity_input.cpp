#include "internal/cavity_input.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "internal/exact_range.h"
#include "lastresort/errors.h"

namespace lastresort::internal {
namespace {

// Local ids are packed 16 bits each into tet keys.
constexpr Index kMaxCavityPoints = 65535;

std::string name_tri(const Tri& t) {
  return "(" + std::to_string(t[0]) + "," + std::to_string(t[1]) + "," + std::to_string(t[2]) + ")";
}

void check_triangles(PointsView points, const std::vector<Tri>& tris, const char* what) {
  std::vector<std::vector<Index>> bad;
  for (std::size_t f = 0; f < tris.size(); ++f)
    for (Index v : tris[f])
      if (v < 0 || v >= points.count) {
        bad.push_back({static_cast<Index>(f)});
        break;
      }
  if (!bad.empty())
    throw Error(ErrorCode::invalid_argument,
                std::string("fill_cavity: ") + what + " triangle " + std::to_string(bad[0][0]) +
                    " " + name_tri(tris[bad[0][0]]) + " has a vertex index outside [0, " +
                    std::to_string(points.count) + ")",
                ElementKind::face, bad);
  for (std::size_t f = 0; f < tris.size(); ++f) {
    const Tri& t = tris[f];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) bad.push_back({static_cast<Index>(f)});
  }
  if (!bad.empty())
    throw Error(ErrorCode::invalid_argument,
                std::string("fill_cavity: ") + what + " triangle " + std::to_string(bad[0][0]) +
                    " " + name_tri(tris[bad[0][0]]) + " repeats a vertex",
                ElementKind::face, bad);
}

Tri sorted(Tri t) {
  std::sort(t.begin(), t.end());
  return t;
}

// Same vertex set twice, within one list or across shell and constraints.
void check_duplicates(const std::vector<Tri>& shell, const std::vector<Tri>& constraints) {
  // Sorted (vertex set, index) pairs, not a map: no allocation per triangle.
  std::vector<std::pair<Tri, Index>> keyed;
  const Index ns = static_cast<Index>(shell.size());
  keyed.reserve(shell.size() + constraints.size());
  for (Index f = 0; f < ns + static_cast<Index>(constraints.size()); ++f)
    keyed.emplace_back(sorted(f < ns ? shell[f] : constraints[f - ns]), f);
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::vector<Index>> bad;  // (first occurrence, later one), by the later one
  for (std::size_t i = 1, first = 0; i < keyed.size(); ++i) {
    if (keyed[i].first != keyed[first].first) first = i;
    else bad.push_back({keyed[first].second, keyed[i].second});
  }
  std::sort(bad.begin(), bad.end(), [](const auto& x, const auto& y) { return x[1] < y[1]; });
  if (!bad.empty())
    throw Error(ErrorCode::invalid_argument,
                "fill_cavity: " + std::to_string(bad.size()) +
                    " duplicate triangle(s) (same vertices twice; indices count shell then "
                    "constraints), first: " +
                    std::to_string(bad[0][0]) + " and " + std::to_string(bad[0][1]),
                ElementKind::face, bad);
}

// Closed and edge-manifold with consistent orientation: every directed edge
// occurs exactly once and its reverse exactly once.
void check_closed_manifold(const std::vector<Tri>& shell) {
  std::vector<Edge> directed;  // sorted, not a map: no allocation per edge
  directed.reserve(3 * shell.size());
  for (const Tri& t : shell)
    for (int i = 0; i < 3; ++i) directed.push_back({t[i], t[(i + 1) % 3]});
  std::sort(directed.begin(), directed.end());
  std::vector<std::vector<Index>> border, overused;
  for (std::size_t i = 0; i < directed.size();) {
    const Edge e = directed[i];
    std::size_t j = i + 1;
    while (j < directed.size() && directed[j] == e) ++j;
    if (j - i > 1) overused.push_back({e[0], e[1]});
    if (!std::binary_search(directed.begin(), directed.end(), Edge{e[1], e[0]}))
      border.push_back({e[0], e[1]});
    i = j;
  }
  if (!border.empty())
    throw Error(ErrorCode::invalid_argument,
                "fill_cavity: the shell is not closed: " + std::to_string(border.size()) +
                    " directed edge(s) without their reverse, first (" +
                    std::to_string(border[0][0]) + "," + std::to_string(border[0][1]) + ")",
                ElementKind::edge, border);
  if (!overused.empty())
    throw Error(ErrorCode::invalid_argument,
                "fill_cavity: the shell is not edge-manifold or not consistently oriented: " +
                    std::to_string(overused.size()) +
                    " directed edge(s) used by more than one triangle, first (" +
                    std::to_string(overused[0][0]) + "," + std::to_string(overused[0][1]) + ")",
                ElementKind::edge, overused);
}

}  // namespace

void make_cavity_problem(PointsView points, const std::vector<Tri>& shell,
                         const std::vector<Tri>& constraints,
                         const std::vector<Index>& free_points, CavityProblem& problem,
                         bool shell_of_mesh) {
  problem.global.clear();
  problem.xyz.clear();
  problem.faces.clear();
  problem.free_points.clear();
  if (shell.size() < 4)
    throw Error(ErrorCode::invalid_argument,
                "fill_cavity: a closed shell needs at least 4 triangles, got " +
                    std::to_string(shell.size()));
  if (points.count > 0 && points.data == nullptr)
    throw Error(ErrorCode::invalid_argument, "fill_cavity: null point array");
  check_triangles(points, shell, "shell");
  check_triangles(points, constraints, "constraint");
  for (Index v : free_points)
    if (v < 0 || v >= points.count)
      throw Error(ErrorCode::invalid_argument,
                  "fill_cavity: free point " + std::to_string(v) + " is outside [0, " +
                      std::to_string(points.count) + ")",
                  ElementKind::vertex, {{v}});
  if (!shell_of_mesh) {
    check_duplicates(shell, constraints);
    check_closed_manifold(shell);
  }

  std::vector<Index>& g = problem.global;
  for (const Tri& t : shell) g.insert(g.end(), t.begin(), t.end());
  for (const Tri& t : constraints) g.insert(g.end(), t.begin(), t.end());
  std::vector<Index> on_faces = g;
  std::sort(on_faces.begin(), on_faces.end());
  on_faces.erase(std::unique(on_faces.begin(), on_faces.end()), on_faces.end());
  g.insert(g.end(), free_points.begin(), free_points.end());
  std::sort(g.begin(), g.end());
  g.erase(std::unique(g.begin(), g.end()), g.end());
  if (problem.size() > kMaxCavityPoints)
    throw Error(ErrorCode::invalid_argument,
                "fill_cavity: " + std::to_string(problem.size()) + " cavity points, at most " +
                    std::to_string(kMaxCavityPoints) + " supported");

  std::vector<std::vector<Index>> non_finite;
  problem.xyz.reserve(3 * g.size());
  for (Index v : g) {
    const double* p = points[v];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      non_finite.push_back({v});
    problem.xyz.insert(problem.xyz.end(), p, p + 3);
  }
  if (!non_finite.empty())
    throw Error(ErrorCode::non_finite,
                "fill_cavity: point " + std::to_string(non_finite[0][0]) +
                    " has a non-finite coordinate",
                ElementKind::vertex, non_finite);
  // Into the predicates' exact range, looking at the cavity's points only: a
  // scan of the whole mesh per cavity made recovery quadratic in mesh size.
  const int exponent = exactness_scale_exponent(PointsView{problem.xyz.data(), problem.size()},
                                                "fill_cavity", g.data());
  if (exponent != 0)
    for (double& x : problem.xyz) x = std::ldexp(x, exponent);

  auto local = [&](Index v) {
    return static_cast<Index>(std::lower_bound(g.begin(), g.end(), v) - g.begin());
  };
  for (const Tri& t : shell) problem.faces.push_back({local(t[0]), local(t[2]), local(t[1])});
  for (const Tri& t : constraints) {
    problem.faces.push_back({local(t[0]), local(t[1]), local(t[2])});
    problem.faces.push_back({local(t[0]), local(t[2]), local(t[1])});
  }
  for (Index v : free_points)
    if (!std::binary_search(on_faces.begin(), on_faces.end(), v))
      problem.free_points.push_back(local(v));
  std::sort(problem.free_points.begin(), problem.free_points.end());
  problem.free_points.erase(std::unique(problem.free_points.begin(), problem.free_points.end()),
                            problem.free_points.end());
}

}  // namespace lastresort::internal

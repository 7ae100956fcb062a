#include "lastresort/surface.h"

#include <cmath>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <random>

#include "internal/bvh.h"
#include "lastresort/errors.h"
#include "lastresort/tet_mesh.h"
#include "meshcore_fixtures.h"

using namespace lastresort;
using meshcore_fixtures::cube5;
using meshcore_fixtures::Mesh;

namespace {

SurfaceReport check(const Mesh& m, bool allow_interfaces = false) {
  SurfaceCheckOptions options;
  options.allow_interfaces = allow_interfaces;
  return check_surface(view(m.points), m.surface, options);
}

std::vector<Edge> edges_of(const Tri& t) {
  std::vector<Edge> e = {sorted_edge(t[0], t[1]), sorted_edge(t[1], t[2]), sorted_edge(t[0], t[2])};
  std::sort(e.begin(), e.end());
  return e;
}

// A tetrahedron's outward surface, appended to m with its own four points.
void add_tetra(Mesh& m, const Point& a, const Point& b, const Point& c, const Point& d) {
  const Index base = static_cast<Index>(m.points.size());
  m.points.insert(m.points.end(), {a, b, c, d});
  const Point centre = {(a[0] + b[0] + c[0] + d[0]) / 4, (a[1] + b[1] + c[1] + d[1]) / 4,
                        (a[2] + b[2] + c[2] + d[2]) / 4};
  for (Tri t : {Tri{0, 1, 2}, Tri{0, 1, 3}, Tri{0, 2, 3}, Tri{1, 2, 3}})
    m.surface.push_back(
        meshcore_fixtures::outward(m.points, {base + t[0], base + t[1], base + t[2]}, centre));
}

// Reads the ASCII PLY files of sample_meshes/ (vertices x y z first, then
// triangles as "3 i j k"), enough for the bundled samples.
Mesh read_sample(const std::string& name) {
  std::string dir = __FILE__;
  dir = dir.substr(0, dir.rfind("/tests/core/"));
  std::ifstream in(dir + "/sample_meshes/" + name);
  Mesh m;
  if (!in) return m;
  std::string line;
  long vertices = 0, faces = 0;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream words(line);
    std::string a, b;
    long count = 0;
    words >> a >> b >> count;
    if (a == "element" && b == "vertex") vertices = count;
    if (a == "element" && b == "face") faces = count;
  }
  for (long v = 0; v < vertices && std::getline(in, line); ++v) {
    std::istringstream words(line);
    Point p;
    words >> p[0] >> p[1] >> p[2];
    m.points.push_back(p);
  }
  for (long f = 0; f < faces && std::getline(in, line); ++f) {
    std::istringstream words(line);
    int n = 0;
    Tri t;
    words >> n >> t[0] >> t[1] >> t[2];
    if (n == 3) m.surface.push_back(t);
  }
  return m;
}

}  // namespace

TEST(Surface, ClosedCubePasses) {
  const auto r = check(cube5());
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.closed());
  EXPECT_TRUE(r.edge_manifold());
  EXPECT_TRUE(r.consistently_oriented());
  EXPECT_TRUE(r.intersecting_pairs.empty());
}

TEST(Surface, RemovedTriangleGivesItsBorderEdges) {
  auto m = cube5();
  const Tri removed = m.surface[7];
  m.surface.erase(m.surface.begin() + 7);
  const auto r = check(m);
  EXPECT_FALSE(r.closed());
  EXPECT_EQ(r.border_edges, edges_of(removed));
  EXPECT_TRUE(r.misoriented_edges.empty());
  EXPECT_TRUE(r.non_manifold_edges.empty());
}

TEST(Surface, FlippedTriangleGivesMisorientedEdges) {
  auto m = cube5();
  std::swap(m.surface[4][0], m.surface[4][1]);
  const auto r = check(m);
  EXPECT_EQ(r.misoriented_edges, edges_of(m.surface[4]));
  EXPECT_TRUE(r.closed());
  EXPECT_TRUE(r.intersecting_pairs.empty());
}

TEST(Surface, NonManifoldEdge) {
  auto m = cube5();
  m.points.push_back({0.5, -1, -1});      // outside, below the edge 0-1
  m.surface.push_back({0, 1, 8});         // a fin on the edge 0-1
  const auto r = check(m);
  EXPECT_EQ(r.non_manifold_edges, (std::vector<Edge>{{0, 1}}));
  EXPECT_EQ(r.border_edges, (std::vector<Edge>{{0, 8}, {1, 8}}));
  EXPECT_TRUE(r.intersecting_pairs.empty());  // the fin only touches along its edge
}

TEST(Surface, DuplicateTriangle) {
  auto m = cube5();
  m.surface.push_back({m.surface[3][2], m.surface[3][1], m.surface[3][0]});  // reversed copy
  m.surface.push_back(m.surface[9]);
  const auto r = check(m);
  EXPECT_EQ(r.duplicate_triangles, (std::vector<Index>{12, 13}));
  EXPECT_TRUE(r.non_manifold_edges.empty());  // duplicates are left out of the edge checks
  EXPECT_TRUE(r.intersecting_pairs.empty());
  EXPECT_FALSE(r.ok());
}

// Two cubes sharing a face, each given as its own closed surface: the shared
// face's triangles come twice, in opposite orientations. With interfaces
// allowed they are interface twins (not duplicates) and the surface is fine;
// without, duplicates as before. A same-orientation repeat stays a duplicate.
TEST(Surface, EachMaterialsOwnSurfaceGivesInterfaceTwins) {
  Mesh m = cube5();
  // The second cube: the first mirrored through its face x = max (then reoriented).
  double x_max = -1e300;
  for (const Point& p : m.points) x_max = std::max(x_max, p[0]);
  const Index n = static_cast<Index>(m.points.size());
  std::vector<Index> mirror(n);
  for (Index v = 0; v < n; ++v) {
    const Point& p = m.points[v];
    if (p[0] == x_max) {
      mirror[v] = v;
      continue;
    }
    mirror[v] = static_cast<Index>(m.points.size());
    m.points.push_back({2 * x_max - p[0], p[1], p[2]});
  }
  const std::size_t first_cube = m.surface.size();
  for (std::size_t f = 0; f < first_cube; ++f) {
    const Tri& t = m.surface[f];
    m.surface.push_back({mirror[t[0]], mirror[t[2]], mirror[t[1]]});  // a mirror flips orientation
  }
  std::vector<Index> twins;  // the second cube's copies of the shared face
  for (std::size_t f = first_cube; f < m.surface.size(); ++f) {
    const Tri& t = m.surface[f];
    if (m.points[t[0]][0] == x_max && m.points[t[1]][0] == x_max && m.points[t[2]][0] == x_max)
      twins.push_back(static_cast<Index>(f));
  }
  ASSERT_EQ(twins.size(), 2u);
  const auto with = check(m, true);
  EXPECT_EQ(with.interface_twins, twins);
  EXPECT_TRUE(with.duplicate_triangles.empty());
  EXPECT_TRUE(with.ok()) << "non-manifold " << with.non_manifold_edges.size() << ", misoriented "
                         << with.misoriented_edges.size();
  const auto without = check(m, false);
  EXPECT_TRUE(without.interface_twins.empty());
  EXPECT_EQ(without.duplicate_triangles, twins);
  m.surface.push_back(m.surface[0]);
  EXPECT_EQ(check(m, true).duplicate_triangles,
            (std::vector<Index>{static_cast<Index>(m.surface.size() - 1)}));
}

TEST(Surface, DegenerateTriangles) {
  auto m = cube5();
  m.points.push_back({0.5, 0, 0});  // 8: on the edge 0-1
  m.points.push_back({0.5, 0, 0});  // 9: same place
  m.surface.push_back({0, 0, 1});   // repeated vertex
  m.surface.push_back({0, 8, 1});   // exactly collinear
  m.surface.push_back({8, 9, 3});   // two coincident points
  const auto r = check(m);
  EXPECT_EQ(r.degenerate_triangles, (std::vector<Index>{12, 13, 14}));
  // A triangle that is only nearly flat is not degenerate.
  Mesh thin;
  thin.points = {{{0, 0, 0}}, {{1, 0, 0}}, {{0.5, std::ldexp(1.0, -190), 0}}};
  thin.surface = {{0, 1, 2}};
  EXPECT_TRUE(check(thin).degenerate_triangles.empty());
}

TEST(Surface, OutOfRangeIndices) {
  auto m = cube5();
  m.surface.push_back({0, 1, 8});
  m.surface.push_back({-1, 1, 2});
  const auto r = check(m);
  EXPECT_EQ(r.out_of_range_triangles, (std::vector<Index>{12, 13}));
  EXPECT_TRUE(r.non_manifold_edges.empty());  // out-of-range triangles are left out
}

TEST(Surface, NonFiniteCoordinatesThrow) {
  auto m = cube5();
  m.points[5][1] = std::numeric_limits<double>::infinity();
  try {
    check(m);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::non_finite);
    EXPECT_EQ(e.elements(), (std::vector<std::vector<Index>>{{5}}));
  }
}

TEST(Surface, TwoCrossingTriangles) {
  Mesh m;
  m.points = {{{0, 0, 0}}, {{2, 0, 0}}, {{0, 2, 0}}, {{0.5, 0.5, -1}}, {{0.5, 0.5, 1}}, {{1, 1.5, 0.5}}};
  m.surface = {{0, 1, 2}, {3, 4, 5}};
  EXPECT_EQ(check(m).intersecting_pairs, (std::vector<std::array<Index, 2>>{{0, 1}}));
  // The same second triangle moved away: no contact.
  for (Index v : {3, 4, 5}) m.points[v][0] += 10;
  EXPECT_TRUE(check(m).intersecting_pairs.empty());
}

TEST(Surface, TetraPiercingTheCube) {
  auto m = cube5();
  // A tetrahedron poking through the face x=1 (surface triangles 10, 11).
  add_tetra(m, {0.5, 0.4, 0.4}, {1.5, 0.5, 0.3}, {1.5, 0.3, 0.6}, {1.5, 0.6, 0.6});
  const auto r = check(m);
  EXPECT_FALSE(r.intersecting_pairs.empty());
  for (const auto& p : r.intersecting_pairs) {
    EXPECT_LT(p[0], 12);   // a cube triangle
    EXPECT_GE(p[1], 12);   // against a tetra triangle
    EXPECT_LT(p[0], p[1]);
  }
  EXPECT_TRUE(std::is_sorted(r.intersecting_pairs.begin(), r.intersecting_pairs.end()));
  EXPECT_TRUE(r.closed());
}

TEST(Surface, TwoCubesSharingAFace) {
  const auto m = meshcore_fixtures::two_cubes();
  const auto with = check(m, true);
  EXPECT_TRUE(with.ok()) << with.non_manifold_edges.size() << " non-manifold, "
                         << with.intersecting_pairs.size() << " intersecting";
  const auto without = check(m, false);
  // The shared square's four sides are in three triangles each.
  EXPECT_EQ(without.non_manifold_edges, (std::vector<Edge>{{1, 3}, {1, 5}, {3, 7}, {5, 7}}));
  EXPECT_TRUE(without.intersecting_pairs.empty());
}

TEST(Surface, TouchingNeighboursAreFine) {
  // The cube with its face y=0 split into a coplanar fan around its centre 8:
  // opposite fan triangles share only vertex 8 and lie in one plane.
  auto m = cube5();
  m.points.push_back({0.5, 0, 0.5});
  std::vector<Tri> surface;
  for (const Tri& t : m.surface)
    if (sorted_face(t) != Tri{0, 1, 4} && sorted_face(t) != Tri{1, 4, 5}) surface.push_back(t);
  for (Tri t : {Tri{0, 1, 8}, Tri{1, 5, 8}, Tri{5, 4, 8}, Tri{4, 0, 8}})
    surface.push_back(meshcore_fixtures::outward(m.points, t, {0.5, 0.5, 0.5}));
  m.surface = surface;
  const auto r = check(m);
  EXPECT_TRUE(r.ok());
}

TEST(Surface, ImproperContactsBetweenNeighboursAndOthers) {
  // Two tetrahedra, the apex of the second exactly at (0.25, 0.25, 0), inside
  // the first one's bottom face: they touch, which an embedded surface cannot.
  Mesh touch;
  add_tetra(touch, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  add_tetra(touch, {0.25, 0.25, 0}, {0, 0, -1}, {1, 0, -1}, {0, 1, -1});
  const auto r = check(touch);
  ASSERT_FALSE(r.intersecting_pairs.empty());
  for (const auto& p : r.intersecting_pairs) {
    EXPECT_LT(p[0], 4);
    EXPECT_GE(p[1], 4);
  }
  // Sharing one vertex but with edges overlapping along a ray from it.
  Mesh ray;
  ray.points = {{{0, 0, 0}}, {{2, 0, 0}}, {{0, 1, 0}}, {{1, 0, 0}}, {{0, 0, 1}}};
  ray.surface = {{0, 1, 2}, {0, 3, 4}};
  EXPECT_EQ(check(ray).intersecting_pairs, (std::vector<std::array<Index, 2>>{{0, 1}}));
  // Sharing one vertex, the far edge of one touching the other: reported.
  Mesh far;
  far.points = {{{0, 0, 0}}, {{2, 0, 0}}, {{0, 2, 0}}, {{0.5, 0.5, 0}}, {{0.5, 0.5, 1}}};
  far.surface = {{0, 1, 2}, {0, 3, 4}};
  EXPECT_EQ(check(far).intersecting_pairs, (std::vector<std::array<Index, 2>>{{0, 1}}));
  // Sharing one vertex and meeting only there (a fold): fine.
  Mesh fold;
  fold.points = {{{0, 0, 0}}, {{2, 0, 0}}, {{0, 2, 0}}, {{-1, -1, 0.5}}, {{-1, -2, 1}}};
  fold.surface = {{0, 1, 2}, {0, 3, 4}};
  EXPECT_TRUE(check(fold).intersecting_pairs.empty());
  // Sharing an edge and folded flat onto each other: overlap, reported.
  Mesh flat;
  flat.points = {{{0, 0, 0}}, {{2, 0, 0}}, {{0, 2, 0}}, {{1, 1.5, 0}}};
  flat.surface = {{0, 1, 2}, {1, 0, 3}};
  EXPECT_EQ(check(flat).intersecting_pairs, (std::vector<std::array<Index, 2>>{{0, 1}}));
  // Sharing an edge, coplanar, on opposite sides: fine.
  flat.points[3] = {1, -1.5, 0};
  EXPECT_TRUE(check(flat).intersecting_pairs.empty());
}

TEST(Surface, SelfIntersectionCanBeSkipped) {
  Mesh m;
  m.points = {{{0, 0, 0}}, {{2, 0, 0}}, {{0, 2, 0}}, {{0.5, 0.5, -1}}, {{0.5, 0.5, 1}}, {{1, 1.5, 0.5}}};
  m.surface = {{0, 1, 2}, {3, 4, 5}};
  SurfaceCheckOptions options;
  options.self_intersections = false;
  EXPECT_TRUE(check_surface(view(m.points), m.surface, options).intersecting_pairs.empty());
}

TEST(Surface, BoxTreeFindsExactlyTheOverlappingPairs) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(0, 10), len(0, 1.5);
  std::vector<internal::Box> boxes;
  for (int i = 0; i < 500; ++i) {
    internal::Box b;
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = u(rng);
      b.hi[k] = b.lo[k] + (i % 50 == 0 ? 0.0 : len(rng));  // some flat boxes
    }
    boxes.push_back(b);
  }
  boxes.push_back(boxes[7]);  // identical boxes overlap
  std::vector<std::array<Index, 2>> brute, tree_pairs;
  for (Index i = 0; i < Index(boxes.size()); ++i)
    for (Index j = i + 1; j < Index(boxes.size()); ++j)
      if (internal::boxes_overlap(boxes[i], boxes[j])) brute.push_back({i, j});
  const internal::BoxTree tree(boxes);
  tree.for_each_overlapping_pair([&](Index i, Index j) {
    EXPECT_LT(i, j);
    tree_pairs.push_back({i, j});
  });
  std::sort(tree_pairs.begin(), tree_pairs.end());
  EXPECT_EQ(tree_pairs, brute);
  // Split into tasks (for threads), the same pairs come out, each once.
  for (int wanted : {1, 7, 64, 100000}) {
    const auto tasks = tree.pair_tasks(wanted);
    EXPECT_FALSE(tasks.empty());
    if (wanted > 1) EXPECT_GT(tasks.size(), 1u);
    std::vector<std::array<Index, 2>> split;
    for (const auto& task : tasks)
      tree.for_each_overlapping_pair(task, [&](Index i, Index j) { split.push_back({i, j}); });
    std::sort(split.begin(), split.end());
    EXPECT_EQ(split, brute) << wanted << " tasks wanted";
  }
  std::vector<Index> hits;
  tree.for_each_overlapping(boxes[3], [&](Index i) { hits.push_back(i); });
  std::sort(hits.begin(), hits.end());
  std::vector<Index> expected;
  for (Index i = 0; i < Index(boxes.size()); ++i)
    if (internal::boxes_overlap(boxes[i], boxes[3])) expected.push_back(i);
  EXPECT_EQ(hits, expected);
  // Boxes that only touch at a face count as overlapping (<=, no epsilon).
  internal::Box a{{0, 0, 0}, {1, 1, 1}}, b{{1, 0, 0}, {2, 1, 1}};
  EXPECT_TRUE(internal::boxes_overlap(a, b));
}

TEST(Surface, GridBoundaryIsClean) {
  // The boundary of a 20³ Kuhn grid: 4800 triangles, nearly all with coplanar neighbours.
  auto m = meshcore_fixtures::kuhn_grid(20);
  for (const auto& f : boundary_faces(m.tets)) m.surface.push_back(f.vertices);
  const auto r = check(m);
  EXPECT_TRUE(r.ok());
}

TEST(Surface, SphereIsCleanAndDentedSphereIsNot) {
  auto m = meshcore_fixtures::uv_sphere(60, 80);  // 9600 triangles
  const auto r = check(m);
  EXPECT_TRUE(r.ok()) << r.intersecting_pairs.size() << " intersecting pairs";
  // Push one vertex through to the far side: its fan now crosses the opposite cap.
  m.points[1 + 30 * 80] = {-1.5, 0, 0};
  const auto dented = check(m);
  EXPECT_TRUE(dented.closed());
  EXPECT_FALSE(dented.intersecting_pairs.empty());
  for (const auto& p : dented.intersecting_pairs) {
    const Tri& a = m.surface[p[0]];
    const Tri& b = m.surface[p[1]];
    const Index moved = 1 + 30 * 80;
    const bool involves = std::count(a.begin(), a.end(), moved) + std::count(b.begin(), b.end(), moved) > 0;
    EXPECT_TRUE(involves);
  }
}

TEST(Surface, BundledSampleSurfaces) {
  for (const char* name : {"folded_sphere_small.ply", "folded_sphere.ply", "nested_shells.ply",
                           "schonhardt.ply"}) {
    const Mesh m = read_sample(name);
    ASSERT_FALSE(m.surface.empty()) << name;
    const auto r = check(m);
    EXPECT_TRUE(r.ok()) << name << ": " << r.border_edges.size() << " border, "
                        << r.non_manifold_edges.size() << " non-manifold, "
                        << r.misoriented_edges.size() << " misoriented, "
                        << r.intersecting_pairs.size() << " intersecting";
  }
  // Two boxes with their interface listed once: fine only with allow_interfaces.
  const Mesh twins = read_sample("twin_boxes.ply");
  ASSERT_FALSE(twins.surface.empty());
  EXPECT_TRUE(check(twins, true).ok());
  const auto strict = check(twins, false);
  EXPECT_FALSE(strict.non_manifold_edges.empty());
  EXPECT_TRUE(strict.intersecting_pairs.empty());
}

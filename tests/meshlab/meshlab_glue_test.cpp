// The plugin's work without MeshLab: float vertex matching, selections and
// layers made from core results, and errors turned into selections.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "lastresort/errors.h"
#include "lastresort/medit_io.h"
#include "lastresort_filters.h"
#include "point_matching.h"

namespace lastresort::meshlab {
namespace {

namespace fs = std::filesystem;

FloatPoint rounded(const Point& p) {
  return {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])};
}

TEST(MatchVertices, FindsTheTetPointOfEachFloatVertex) {
  const std::vector<Point> points = {{0.1, 0.2, 0.3}, {1.0 / 3, 2.0 / 3, 1.0}, {-5.0000001, 4, 3}, {7, 7, 7}};
  // The layer lists the points in another order, rounded to float.
  const std::vector<FloatPoint> vertices = {rounded(points[2]), rounded(points[0]), rounded(points[1])};
  EXPECT_EQ(match_vertices(vertices, points), (std::vector<Index>{2, 0, 1}));
}

TEST(MatchVertices, ToleranceIsOneFloatUlpAtTheLargestCoordinate) {
  const double big = 8.0;  // float ulp at 8 is 2^-20
  const double ulp = std::ldexp(1.0, -20);
  const std::vector<Point> points = {{big, 0, 0}, {0, 0, 1.0 + 0.9 * ulp}, {0, 1, 0}, {0, 0, 0}};
  EXPECT_EQ(match_vertices({{0, 0, 1}}, points), (std::vector<Index>{1}));
  try {
    match_vertices({{0, 0, 1}, {0, 0, static_cast<float>(0.5)}}, {{big, 0, 0}, {0, 0, 1.0 + 2.5 * ulp}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::unmatched_vertex);
    EXPECT_EQ(e.element_kind(), ElementKind::vertex);
    EXPECT_EQ(e.elements(), (std::vector<std::vector<Index>>{{0}, {1}}));
    EXPECT_NE(std::string(e.what()).find("vertices 0, 1"), std::string::npos) << e.what();
  }
}

TEST(MatchVertices, NearestWinsAndTiesGoToTheSmallerIndex) {
  // Offsets of 2^-24 and 2^-25 from 1 are exact doubles, so the distances are exact.
  const double half_ulp = std::ldexp(1.0, -24), quarter_ulp = std::ldexp(1.0, -25);
  EXPECT_EQ(match_vertices({{1, 0, 0}}, {{1 + half_ulp, 0, 0}, {1 - quarter_ulp, 0, 0}}), (std::vector<Index>{1}));
  EXPECT_EQ(match_vertices({{1, 0, 0}}, {{1 + half_ulp, 0, 0}, {1 + quarter_ulp, 0, 0}, {1 - quarter_ulp, 0, 0}}),
            (std::vector<Index>{1}));
  EXPECT_EQ(match_vertices({{1, 0, 0}}, {{1 + half_ulp, 0, 0}, {1 - quarter_ulp, 0, 0}, {1 + quarter_ulp, 0, 0}}),
            (std::vector<Index>{1}));
}

TEST(MatchVertices, DuplicatedVerticesAndNonFiniteAreNamed) {
  const std::vector<Point> points = {{0, 0, 0}, {1, 0, 0}};
  try {
    match_vertices({{1, 0, 0}, {0, 0, 0}, {1, 0, 0}}, points);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::unmatched_vertex);
    EXPECT_EQ(e.elements(), (std::vector<std::vector<Index>>{{0}, {2}}));
  }
  try {
    match_vertices({{0, 0, 0}, {std::numeric_limits<float>::quiet_NaN(), 0, 0}}, points);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::non_finite);
    EXPECT_EQ(e.elements(), (std::vector<std::vector<Index>>{{1}}));
  }
}

// A unit tet split at an interior point into 4 tets, as a file; its surface as a layer.
class GlueTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lastresort_glue_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    file_.mesh.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.2, 0.2, 0.2}};
    // Faces of the big tet (0,1,2,3), each coned to point 4 (positively oriented).
    for (const auto& lf : kTetFaces) file_.mesh.tets.push_back({lf[0], lf[1], lf[2], 4});
    tets_ = (dir_ / "split.mesh").string();
    write_medit(tets_, file_);
    for (const Point& p : file_.mesh.points) layer_.vertices.push_back(rounded(p));
    for (const auto& lf : kTetFaces) layer_.faces.push_back({lf[0], lf[1], lf[2]});
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  TetMeshFile file_;
  std::string tets_;
  SurfaceLayer layer_;
};

TEST_F(GlueTest, MissingFacesAreSelectedWithTheirVertices) {
  TetSource source;
  source.tet_file = tets_;
  Outcome out = select_missing_faces(layer_, source);
  ASSERT_TRUE(out.ok) << out.error;
  EXPECT_TRUE(out.selected_faces.empty());
  // Interior tet faces count as present, whatever their orientation.
  SurfaceLayer odd = layer_;
  odd.faces = {{1, 2, 3}, {0, 4, 3}};  // (0,3,4) is a tet face; (1,2,3) is too
  out = select_missing_faces(odd, source);
  ASSERT_TRUE(out.ok) << out.error;
  EXPECT_TRUE(out.selected_faces.empty());
  // Without the interior point in a tet, faces through it are missing.
  TetMeshFile one;
  one.mesh.points = file_.mesh.points;
  one.mesh.tets = {{0, 1, 2, 3}};
  write_medit((dir_ / "one.mesh").string(), one);
  source.tet_file = (dir_ / "one.mesh").string();
  odd.faces = {{1, 2, 3}, {0, 4, 3}, {0, 2, 1}};
  out = select_missing_faces(odd, source);
  ASSERT_TRUE(out.ok) << out.error;
  EXPECT_EQ(out.selected_faces, (std::vector<Index>{1}));
  EXPECT_EQ(out.selected_vertices, (std::vector<Index>{0, 3, 4}));
  ASSERT_EQ(out.log.size(), 1u);
  EXPECT_NE(out.log[0].find("Select Missing Boundary Faces: 1 of 3 surface faces"), std::string::npos) << out.log[0];
}

TEST_F(GlueTest, UnmatchedVerticesFailWithThemAndTheirFacesSelected) {
  layer_.vertices[2][1] += 0.01f;
  TetSource source;
  source.tet_file = tets_;
  const Outcome out = select_missing_faces(layer_, source);
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.error.find("vertices 2)"), std::string::npos) << out.error;
  EXPECT_NE(out.error.find("[unmatched_vertex]"), std::string::npos) << out.error;
  EXPECT_EQ(out.selected_vertices, (std::vector<Index>{0, 1, 2, 3}));  // vertex 2 and its faces' vertices
  EXPECT_EQ(out.selected_faces, (std::vector<Index>{0, 1, 3}));        // the faces using vertex 2
}

TEST_F(GlueTest, FlatTetsFailWithALayerOfThem) {
  file_.mesh.points[4] = {0.3, 0.3, 0};  // inside the face (0,1,2): the tet on it is flat
  write_medit(tets_, file_);
  TetSource source;
  source.tet_file = tets_;
  const Outcome out = select_missing_faces(layer_, source);
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.error.find("[invalid_mesh]"), std::string::npos) << out.error;
  ASSERT_EQ(out.layers.size(), 1u);
  EXPECT_EQ(out.layers[0].name, "offending tetrahedra");
  EXPECT_EQ(out.layers[0].faces.size(), 4u);
  EXPECT_TRUE(out.layers[0].selected);
}

TEST_F(GlueTest, LowQualityLayerHasTheFacesOfTheBadTets) {
  TetSource source;
  source.tet_file = tets_;
  FilterParams params;
  params.threshold = 2;  // every tet
  Outcome out = select_low_quality_tets(layer_, source, params);
  ASSERT_TRUE(out.ok) << out.error;
  ASSERT_EQ(out.layers.size(), 1u);
  const NewLayer& low = out.layers[0];
  EXPECT_EQ(low.faces.size(), 16u);
  EXPECT_EQ(low.face_quality.size(), 16u);
  EXPECT_EQ(low.points.size(), 5u);  // compacted: the points these faces use
  EXPECT_NE(out.log.back().find("4 of 4 tets have volume_ratio <= 2"), std::string::npos) << out.log.back();
  params.threshold = 0;
  out = select_low_quality_tets(layer_, source, params);
  EXPECT_TRUE(out.layers[0].faces.empty());
  // No file and no Delaunay: a clear message.
  out = select_low_quality_tets(layer_, TetSource{}, params);
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.error.find("no tet mesh"), std::string::npos) << out.error;
}

TEST_F(GlueTest, UnreadableFileIsAParseErrorMessage) {
  std::FILE* f = std::fopen(tets_.c_str(), "w");
  std::fputs("MeshVersionFormatted 2\nDimension 3\nVertices\n5\n0 0 0 0\n", f);
  std::fclose(f);
  TetSource source;
  source.tet_file = tets_;
  const Outcome out = select_missing_faces(layer_, source);
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.error.find(tets_ + ":6:"), std::string::npos) << out.error;
  EXPECT_NE(out.error.find("[parse_error]"), std::string::npos) << out.error;
}

TEST_F(GlueTest, RecoveryOfAnOpenSurfaceSelectsTheFacesAtItsBorder) {
  layer_.faces.pop_back();  // drop face 3 (0, 2, 1): edges 0-1, 1-2, 2-0 become border edges
  TetSource source;
  source.tet_file = tets_;
  const Outcome out = recover_boundary_filter(layer_, source, FilterParams{});
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.error.find("[open_surface]"), std::string::npos) << out.error;
  EXPECT_EQ(out.selected_faces, (std::vector<Index>{0, 1, 2}));
  EXPECT_EQ(out.selected_vertices, (std::vector<Index>{0, 1, 2, 3}));
}

TEST_F(GlueTest, RecoveryOfAClosedSurfaceKeepsItAsTheBoundary) {
  TetSource source;
  source.tet_file = tets_;
  FilterParams params;
  params.threshold = 0;
  params.output_file = (dir_ / "out.mesh").string();
  const Outcome out = recover_boundary_filter(layer_, source, params);
  ASSERT_TRUE(out.ok) << out.error;
  EXPECT_TRUE(out.selected_faces.empty());
  ASSERT_EQ(out.layers.size(), 3u);
  EXPECT_EQ(out.layers[0].name, "boundary before");
  EXPECT_EQ(out.layers[1].name, "boundary after");
  EXPECT_EQ(out.layers[1].faces.size(), 4u);
  const TetMeshFile written = read_medit(params.output_file);
  EXPECT_EQ(written.mesh.tets.size(), 4u);
  EXPECT_EQ(written.triangles.size(), 4u);  // the surface, for the next tool
}

TEST_F(GlueTest, DelaunayOfTheLayerVerticesAndInteriorPoints) {
  TetSource source;
  source.delaunay = true;
  SurfaceLayer corners = layer_;
  corners.vertices.pop_back();  // the 4 corners; the interior point comes as a point-cloud layer
  source.interior_points = {layer_.vertices[4]};
  Outcome out = select_missing_faces(corners, source);
  ASSERT_TRUE(out.ok) << out.error;
  EXPECT_TRUE(out.selected_faces.empty());
  EXPECT_NE(out.log[0].find("4 tets over 5 points from the Delaunay tetrahedralization of 5 points"),
            std::string::npos)
      << out.log[0];
  // Two layer vertices on one position: named, not silently merged.
  corners.vertices.push_back(corners.vertices[1]);
  out = select_missing_faces(corners, source);
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.error.find("[unmatched_vertex]"), std::string::npos) << out.error;
  EXPECT_EQ(out.selected_vertices, (std::vector<Index>{0, 1, 2, 3, 4}));
}

}  // namespace
}  // namespace lastresort::meshlab

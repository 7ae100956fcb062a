#include "lastresort/medit_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "lastresort/errors.h"

namespace lastresort {
namespace {

namespace fs = std::filesystem;

// A fresh folder per test, removed afterwards.
class MeditIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("lastresort_medit_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  }
  // Runs `read` and returns the parse error's message (fails the test if none).
  template <class F>
  std::string parse_error_of(F&& read) {
    try {
      read();
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::parse_error) << e.what();
      return e.what();
    }
    ADD_FAILURE() << "no error thrown";
    return {};
  }

  fs::path dir_;
};

TetMeshFile two_tets() {
  TetMeshFile f;
  // Values that a short decimal printing would not round-trip.
  f.mesh.points = {{0.1, 1.0 / 3.0, -0.0}, {1e-300, 2.0 / 7.0, 0.0}, {0.0, 1.0, 1e17 + 8.0},
                   {0.3, 0.2, 1.0}, {-5.5, 7.0000000000000009, 3.0}};
  f.mesh.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
  f.mesh.materials = {3, -1};
  f.triangles = {{0, 1, 2}, {2, 3, 4}};
  f.triangle_refs = {7, 8};
  return f;
}

void expect_same(const TetMeshFile& a, const TetMeshFile& b) {
  ASSERT_EQ(a.mesh.points.size(), b.mesh.points.size());
  for (std::size_t i = 0; i < a.mesh.points.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a.mesh.points[i][k], b.mesh.points[i][k]) << i << "," << k;
  EXPECT_EQ(a.mesh.tets, b.mesh.tets);
  EXPECT_EQ(a.mesh.materials, b.mesh.materials);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.triangle_refs, b.triangle_refs);
}

TEST_F(MeditIoTest, MeditRoundTripIsExact) {
  const TetMeshFile in = two_tets();
  write_medit(path("m.mesh"), in);
  expect_same(read_medit(path("m.mesh")), in);
  expect_same(read_tet_mesh_file(path("m.mesh")), in);
}

TEST_F(MeditIoTest, MeditWithoutMaterialsWritesZeroRefs) {
  TetMeshFile in = two_tets();
  in.mesh.materials.clear();
  in.triangles.clear();
  in.triangle_refs.clear();
  write_medit(path("m.mesh"), in);
  const TetMeshFile out = read_medit(path("m.mesh"));
  EXPECT_EQ(out.mesh.materials, (std::vector<Index>{0, 0}));
  EXPECT_TRUE(out.triangles.empty());
}

TEST_F(MeditIoTest, TetgenRoundTripIsExact) {
  const TetMeshFile in = two_tets();
  write_tetgen(path("t.node"), in);
  EXPECT_TRUE(fs::exists(path("t.ele")));
  EXPECT_TRUE(fs::exists(path("t.face")));
  expect_same(read_tetgen(path("t")), in);
  expect_same(read_tet_mesh_file(path("t.ele")), in);
}

TEST_F(MeditIoTest, TetgenWithoutAttributesHasNoMaterials) {
  TetMeshFile in = two_tets();
  in.mesh.materials.clear();
  in.triangles.clear();
  in.triangle_refs.clear();
  write_tet_mesh_file(path("t.node"), in);
  EXPECT_FALSE(fs::exists(path("t.face")));
  expect_same(read_tet_mesh_file(path("t.node")), in);
}

TEST_F(MeditIoTest, ReadsHandWrittenMeditWithCommentsAndSkippedSections) {
  const std::string p = write("h.mesh",
                              "# made by hand\n"
                              "MeshVersionFormatted 1\n"
                              "Dimension\n3\n"
                              "Vertices 4  # count on the keyword's line\n"
                              "0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n"
                              "Edges\n1\n1 2 0\n"
                              "Corners\n2\n1 2\n"
                              "Tetrahedra\n1\n1 2 3 4 5\n"
                              "End\n");
  const TetMeshFile m = read_medit(p);
  ASSERT_EQ(m.mesh.points.size(), 4u);
  EXPECT_EQ(m.mesh.points[3][2], 1.0);
  EXPECT_EQ(m.mesh.tets, (std::vector<Tet>{{0, 1, 2, 3}}));
  EXPECT_EQ(m.mesh.materials, (std::vector<Index>{5}));
}

TEST_F(MeditIoTest, TruncatedMeditNamesFileAndLine) {
  const std::string p = write("t.mesh",
                              "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n"
                              "0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0");
  const std::string msg = parse_error_of([&] { read_medit(p); });
  EXPECT_NE(msg.find(p + ":8:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
}

TEST_F(MeditIoTest, TruncatedTetrahedraSection) {
  const std::string p = write("t.mesh",
                              "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n"
                              "0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\nTetrahedra\n2\n1 2 3 4 0\n");
  const std::string msg = parse_error_of([&] { read_medit(p); });
  EXPECT_NE(msg.find("tetrahedron 2 of 2"), std::string::npos) << msg;
}

TEST_F(MeditIoTest, BadCounts) {
  for (const char* count : {"-3", "abc", "1.5", "99999999999"}) {
    const std::string p = write("c.mesh", std::string("MeshVersionFormatted 2\nDimension 3\nVertices\n") +
                                              count + "\n0 0 0 0\n");
    const std::string msg = parse_error_of([&] { read_medit(p); });
    EXPECT_NE(msg.find(p + ":4:"), std::string::npos) << msg;
  }
  // A huge count fails at the end of the file instead of allocating it.
  const std::string p = write("h.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n2000000000\n0 0 0 0\n");
  EXPECT_NE(parse_error_of([&] { read_medit(p); }).find("truncated"), std::string::npos);
}

TEST_F(MeditIoTest, CorruptValues) {
  const std::string head = "MeshVersionFormatted 2\nDimension 3\nVertices\n1\n";
  for (const char* vertex : {"0 x 0 0", "0 nan 0 0", "0 inf 0 0", "0 0 0 0.5"}) {
    const std::string p = write("v.mesh", head + vertex + "\n");
    const std::string msg = parse_error_of([&] { read_medit(p); });
    EXPECT_NE(msg.find(p + ":5:"), std::string::npos) << msg;
  }
  EXPECT_NE(parse_error_of([&] { read_medit(write("k.mesh", head + "0 0 0 0\nBogus 3\n")); }).find("Bogus"),
            std::string::npos);
  EXPECT_NE(parse_error_of([&] { read_medit(write("d.mesh", "MeshVersionFormatted 2\nDimension 2\n")); })
                .find("3D"),
            std::string::npos);
  parse_error_of([&] { read_medit(write("n.mesh", "solid ascii\n")); });
  parse_error_of([&] { read_medit(write("e.mesh", "")); });
}

TEST_F(MeditIoTest, MeditIndicesAreOneBasedAndChecked) {
  const std::string head =
      "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
      "Tetrahedra\n2\n1 2 3 4 0\n";
  // Line 12 is the second tet; vertex 5 does not exist, and neither does 0 (1-based).
  for (const char* tet : {"2 3 4 5 0", "0 1 2 3 0"}) {
    const std::string p = write("i.mesh", head + tet + "\n");
    const std::string msg = parse_error_of([&] { read_medit(p); });
    EXPECT_NE(msg.find(p + ":12:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("tetrahedron 2"), std::string::npos) << msg;
  }
  // Elements before the vertices are checked once the vertices are known.
  const std::string p = write("o.mesh",
                              "MeshVersionFormatted 2\nTriangles\n1\n1 2 9 0\nDimension 3\nVertices\n3\n"
                              "0 0 0 0\n1 0 0 0\n0 1 0 0\n");
  const std::string msg = parse_error_of([&] { read_medit(p); });
  EXPECT_NE(msg.find(p + ":4:"), std::string::npos) << msg;
  const TetMeshFile ok = read_medit(write("ok.mesh", head + "4 3 2 1 0\n"));
  EXPECT_EQ(ok.mesh.tets[1], (Tet{3, 2, 1, 0}));
}

TEST_F(MeditIoTest, TetgenNumberingFromZeroOrOne) {
  for (int first : {0, 1}) {
    const std::string base = path("z" + std::to_string(first));
    std::ofstream(base + ".node") << "# points\n4 3 1 1\n"
                                  << first << " 0 0 0 9.5 1\n"
                                  << first + 1 << " 1 0 0 9.5 1\n"
                                  << first + 2 << " 0 1 0 9.5 1\n"
                                  << first + 3 << " 0 0 1 9.5 0\n";
    std::ofstream(base + ".ele") << "1 4 1\n" << first << " " << first << " " << first + 1 << " "
                                 << first + 2 << " " << first + 3 << " 2\n";
    std::ofstream(base + ".face") << "1 0\n" << first << " " << first + 2 << " " << first + 1 << " "
                                  << first << "\n";
    const TetMeshFile m = read_tetgen(base + ".node");
    EXPECT_EQ(m.mesh.points.size(), 4u);
    EXPECT_EQ(m.mesh.points[1][0], 1.0);
    EXPECT_EQ(m.mesh.tets, (std::vector<Tet>{{0, 1, 2, 3}}));
    EXPECT_EQ(m.mesh.materials, (std::vector<Index>{2}));
    EXPECT_EQ(m.triangles, (std::vector<Tri>{{2, 1, 0}}));
    EXPECT_TRUE(m.triangle_refs.empty());
  }
}

TEST_F(MeditIoTest, TetgenErrors) {
  const std::string node = "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n";
  write("a.node", node);
  // Out of range (numbering from 1: 0 and 5 do not exist), on line 2.
  for (const char* ele : {"1 4 0\n1 1 2 3 5\n", "1 4 0\n1 0 1 2 3\n"}) {
    write("a.ele", ele);
    const std::string msg = parse_error_of([&] { read_tetgen(path("a")); });
    EXPECT_NE(msg.find(path("a.ele") + ":2:"), std::string::npos) << msg;
  }
  write("a.ele", "2 4 0\n1 1 2 3 4\n");  // truncated
  EXPECT_NE(parse_error_of([&] { read_tetgen(path("a")); }).find("truncated"), std::string::npos);
  write("a.ele", "1 4 0\n7 1 2 3 4\n");  // wrong element number
  parse_error_of([&] { read_tetgen(path("a")); });
  write("a.ele", "1 4 1\n1 1 2 3 4 1.5\n");  // non-integer region
  parse_error_of([&] { read_tetgen(path("a")); });
  write("a.ele", "1 5 0\n1 1 2 3 4 1\n");  // bad nodes per tet
  parse_error_of([&] { read_tetgen(path("a")); });
  write("a.ele", "1 4 0\n1 1 2 3 4\n1 2 3 4\n");  // extra data: a wrong count
  parse_error_of([&] { read_tetgen(path("a")); });
  write("a.ele", "1 4 0\n1 1 2 3 4\n");
  write("a.node", "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n");  // truncated points
  EXPECT_NE(parse_error_of([&] { read_tetgen(path("a")); }).find(path("a.node") + ":5:"), std::string::npos);
}

TEST_F(MeditIoTest, MissingFilesAndUnknownFormats) {
  try {
    read_medit(path("none.mesh"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::io_error);
    EXPECT_NE(std::string(e.what()).find("none.mesh"), std::string::npos);
  }
  write("only.node", "0 3 0 0\n");
  try {
    read_tetgen(path("only.node"));  // no .ele
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::io_error);
  }
  try {
    read_tet_mesh_file(path("x.vtk"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_argument);
  }
}

TEST_F(MeditIoTest, WritesAreAtomicAndLeaveNoTemporaries) {
  write("m.mesh", "old contents");
  write_medit(path("m.mesh"), two_tets());
  expect_same(read_medit(path("m.mesh")), two_tets());
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_EQ(entry.path().filename(), "m.mesh") << "left over: " << entry.path();

  // Invalid data: nothing is written at all, the old file stays.
  TetMeshFile bad = two_tets();
  bad.mesh.tets[1][3] = 5;
  EXPECT_THROW(write_medit(path("m.mesh"), bad), Error);
  expect_same(read_medit(path("m.mesh")), two_tets());
  bad = two_tets();
  bad.mesh.materials.pop_back();
  EXPECT_THROW(write_tetgen(path("t"), bad), Error);
  EXPECT_FALSE(fs::exists(path("t.node")));

  try {
    write_medit(path("no/such/folder/m.mesh"), two_tets());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::io_error);
  }
}

}  // namespace
}  // namespace lastresort

namespace lastresort {
namespace {

TEST(OrientTetsPositive, FlipsNegativeTetsOnly) {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.tets = {{0, 1, 2, 3}, {0, 1, 2, 4}};  // the second is negative
  EXPECT_EQ(orient_tets_positive(m), 1);
  EXPECT_EQ(m.tets[0], (Tet{0, 1, 2, 3}));
  EXPECT_EQ(m.tets[1], (Tet{0, 1, 4, 2}));
  EXPECT_EQ(orient_tets_positive(m), 0);
}

TEST(OrientTetsPositive, NamesFlatAndOutOfRangeTetsAndKeepsTheMesh) {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}};
  m.tets = {{0, 1, 3, 2}, {0, 1, 2, 4}, {0, 1, 2, 9}};  // negative, flat, out of range
  const auto before = m.tets;
  try {
    orient_tets_positive(m);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_mesh);
    EXPECT_EQ(e.element_kind(), ElementKind::tet);
    EXPECT_EQ(e.elements(), (std::vector<std::vector<Index>>{{1}, {2}}));
  }
  EXPECT_EQ(m.tets, before);
}

}  // namespace
}  // namespace lastresort

#include "lastresort/medit_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>

#include "lastresort/errors.h"
#include "lastresort/predicates.h"
#include "internal/exact_range.h"

namespace lastresort {
namespace {

// ---------------------------------------------------------------- reading

std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::io_error, "cannot open " + path + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(ErrorCode::io_error, "cannot read " + path);
  return text.str();
}

std::string describe(const std::string& s) { return s; }
std::string describe(const char* s) { return s; }
template <class F>
std::string describe(const F& f) { return f(); }

// Whitespace-separated tokens with '#' comments to the end of the line; knows the
// line of each token so that every parse error can name it.
class Tokens {
 public:
  Tokens(std::string path, std::string text) : path_(std::move(path)), text_(std::move(text)) {}

  // Next token, or an empty view at the end of the file.
  std::string_view next() {
    skip_blank();
    line_ = next_line_;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != '#') ++pos_;
    return std::string_view(text_).substr(start, pos_ - start);
  }
  bool at_end() {
    skip_blank();
    return pos_ >= text_.size();
  }
  int line() const { return line_; }
  const std::string& path() const { return path_; }

  [[noreturn]] void fail(const std::string& what, int line = -1) const {
    throw Error(ErrorCode::parse_error,
                path_ + ":" + std::to_string(line < 0 ? line_ : line) + ": " + what);
  }

  // `what` is a string or a callable giving one; called only on failure, so the
  // hot loops build no message strings.
  template <class What>
  long long integer(const What& what) {
    const std::string_view tok = next();
    if (tok.empty()) fail("file ends while reading " + describe(what) + " (truncated file)");
    long long value = 0;
    const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), value);
    if (ec != std::errc() || end != tok.data() + tok.size())
      fail("expected an integer for " + describe(what) + ", found '" + std::string(tok) + "'");
    return value;
  }

  template <class What>
  double real(const What& what) {
    const std::string_view tok = next();
    if (tok.empty()) fail("file ends while reading " + describe(what) + " (truncated file)");
    double value = 0;
    const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), value);
    if (ec != std::errc() || end != tok.data() + tok.size())
      fail("expected a number for " + describe(what) + ", found '" + std::string(tok) + "'");
    if (!std::isfinite(value)) fail("non-finite value '" + std::string(tok) + "' for " + describe(what));
    return value;
  }

  // A count of entries: non-negative and small enough to be an Index.
  Index count(const std::string& what) {
    const long long n = integer(what);
    if (n < 0 || n > std::numeric_limits<Index>::max())
      fail("bad count " + std::to_string(n) + " for " + what);
    return static_cast<Index>(n);
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
  void skip_blank() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++next_line_;
        ++pos_;
      } else if (is_space(c)) {
        ++pos_;
      } else if (c == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
  }

  std::string path_;
  std::string text_;
  std::size_t pos_ = 0;
  int next_line_ = 1;
  int line_ = 1;
};

// Growing a vector to a count read from the file: never reserve more than a
// bounded amount up front, so a corrupt huge count fails at the end of the file
// instead of exhausting memory.
template <class T>
void reserve_bounded(std::vector<T>& v, Index n) {
  v.reserve(static_cast<std::size_t>(std::min<Index>(n, 1 << 20)));
}

// An element's vertex numbers as read, with its line, checked once all points are known.
struct PendingIndices {
  std::vector<int> lines;
  void check(const Tokens& tokens, const Index* indices, std::size_t count, int arity,
             Index point_count, const char* what) const {
    for (std::size_t e = 0; e < count; ++e)
      for (int k = 0; k < arity; ++k) {
        const Index v = indices[e * arity + k];
        if (v < 0 || v >= point_count)
          tokens.fail(std::string(what) + " " + std::to_string(e + 1) + " uses vertex " +
                          std::to_string(static_cast<long long>(v) + offset) +
                          ", outside the " + std::to_string(point_count) + " vertices numbered from " +
                          std::to_string(offset),
                      lines[e]);
      }
  }
  long long offset = 1;  // the file's first vertex number
};

template <class What>
Index read_vertex_number(Tokens& tokens, long long first, const What& what) {
  const long long v = std::max(tokens.integer(what), std::numeric_limits<long long>::min() + 1) - first;
  // Out-of-range values are reported by PendingIndices::check; clamp to a
  // representable out-of-range marker meanwhile.
  if (v < std::numeric_limits<Index>::min() || v > std::numeric_limits<Index>::max())
    tokens.fail("vertex number out of range in " + describe(what));
  return static_cast<Index>(v);
}

bool equals_nocase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

// Medit sections the reader does not use, with the number of tokens per entry.
int skipped_section_arity(std::string_view keyword) {
  static const std::pair<const char*, int> known[] = {
      {"Edges", 3},         {"Quadrilaterals", 5},     {"Hexahedra", 9},
      {"Prisms", 7},        {"Pyramids", 6},           {"Corners", 1},
      {"Ridges", 1},        {"RequiredVertices", 1},   {"RequiredEdges", 1},
      {"RequiredTriangles", 1}, {"RequiredTetrahedra", 1}, {"Normals", 3},
      {"Tangents", 3},      {"NormalAtVertices", 2},   {"TangentAtVertices", 2},
      {"NormalAtTriangleVertices", 3}, {"TangentAtEdgeVertices", 3},
  };
  for (const auto& [name, arity] : known)
    if (equals_nocase(keyword, name)) return arity;
  return -1;
}

}  // namespace

TetMeshFile read_medit(const std::string& path) {
  Tokens tokens(path, read_whole_file(path));
  TetMeshFile out;
  PendingIndices tet_lines, tri_lines;
  bool seen_vertices = false, seen_tets = false, seen_triangles = false;
  const std::string_view first = tokens.next();
  if (!equals_nocase(first, "MeshVersionFormatted"))
    tokens.fail("not a Medit ASCII file: expected 'MeshVersionFormatted', found '" +
                std::string(first) + "'");
  const long long version = tokens.integer("MeshVersionFormatted");
  if (version < 1 || version > 4) tokens.fail("unknown MeshVersionFormatted " + std::to_string(version));

  for (;;) {
    const std::string_view keyword = tokens.next();
    if (keyword.empty() || equals_nocase(keyword, "End")) break;
    const int keyword_line = tokens.line();
    auto once = [&](bool& seen) {
      if (seen) tokens.fail("second '" + std::string(keyword) + "' section");
      seen = true;
    };
    if (equals_nocase(keyword, "Dimension")) {
      const long long dim = tokens.integer("Dimension");
      if (dim != 3) tokens.fail("only 3D meshes are supported, Dimension is " + std::to_string(dim));
    } else if (equals_nocase(keyword, "Vertices")) {
      once(seen_vertices);
      const Index n = tokens.count("the number of Vertices");
      reserve_bounded(out.mesh.points, n);
      for (Index i = 0; i < n; ++i) {
        const auto what = [&] { return std::string() + "vertex " + std::to_string(i + 1) + " of " + std::to_string(n) +
                                 " (section at line " + std::to_string(keyword_line) + ")"; };
        Point p;
        for (double& c : p) c = tokens.real(what);
        tokens.integer([&] { return what() + " reference"; });
        out.mesh.points.push_back(p);
      }
    } else if (equals_nocase(keyword, "Tetrahedra")) {
      once(seen_tets);
      const Index n = tokens.count("the number of Tetrahedra");
      reserve_bounded(out.mesh.tets, n);
      reserve_bounded(out.mesh.materials, n);
      for (Index i = 0; i < n; ++i) {
        const auto what = [&] { return std::string() + "tetrahedron " + std::to_string(i + 1) + " of " + std::to_string(n); };
        Tet t;
        for (Index& v : t) v = read_vertex_number(tokens, 1, what);
        tet_lines.lines.push_back(tokens.line());
        const long long ref = tokens.integer([&] { return what() + " reference"; });
        if (ref < std::numeric_limits<Index>::min() || ref > std::numeric_limits<Index>::max())
          tokens.fail("reference out of range in " + what());
        out.mesh.tets.push_back(t);
        out.mesh.materials.push_back(static_cast<Index>(ref));
      }
    } else if (equals_nocase(keyword, "Triangles")) {
      once(seen_triangles);
      const Index n = tokens.count("the number of Triangles");
      reserve_bounded(out.triangles, n);
      reserve_bounded(out.triangle_refs, n);
      for (Index i = 0; i < n; ++i) {
        const auto what = [&] { return std::string() + "triangle " + std::to_string(i + 1) + " of " + std::to_string(n); };
        Tri f;
        for (Index& v : f) v = read_vertex_number(tokens, 1, what);
        tri_lines.lines.push_back(tokens.line());
        const long long ref = tokens.integer([&] { return what() + " reference"; });
        if (ref < std::numeric_limits<Index>::min() || ref > std::numeric_limits<Index>::max())
          tokens.fail("reference out of range in " + what());
        out.triangles.push_back(f);
        out.triangle_refs.push_back(static_cast<Index>(ref));
      }
    } else if (const int arity = skipped_section_arity(keyword); arity > 0) {
      const Index n = tokens.count("the number of " + std::string(keyword));
      for (long long i = 0; i < static_cast<long long>(n) * arity; ++i)
        if (tokens.next().empty())
          tokens.fail("file ends inside the '" + std::string(keyword) + "' section of line " +
                      std::to_string(keyword_line) + " (truncated file)");
    } else {
      tokens.fail("unknown keyword '" + std::string(keyword) + "'");
    }
  }
  if (!seen_vertices) tokens.fail("no 'Vertices' section");
  const auto point_count = static_cast<Index>(out.mesh.points.size());
  tet_lines.check(tokens, out.mesh.tets.empty() ? nullptr : out.mesh.tets.front().data(),
                  out.mesh.tets.size(), 4, point_count, "tetrahedron");
  tri_lines.check(tokens, out.triangles.empty() ? nullptr : out.triangles.front().data(),
                  out.triangles.size(), 3, point_count, "triangle");
  return out;
}

namespace {

std::string tetgen_base(const std::string& path) {
  for (const char* ext : {".node", ".ele", ".face"}) {
    const std::size_t n = std::strlen(ext);
    if (path.size() > n && path.compare(path.size() - n, n, ext) == 0)
      return path.substr(0, path.size() - n);
  }
  return path;
}

bool file_exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

// A TetGen element number must follow its predecessor (TetGen writes them in order).
template <class What>
void expect_number(Tokens& tokens, long long expected, const What& what) {
  const long long got = tokens.integer([&] { return describe(what) + " number"; });
  if (got != expected)
    tokens.fail(describe(what) + ": expected number " + std::to_string(expected) + ", found " +
                std::to_string(got));
}

}  // namespace

TetMeshFile read_tetgen(const std::string& path) {
  const std::string base = tetgen_base(path);
  TetMeshFile out;
  long long first = 0;
  {
    Tokens tokens(base + ".node", read_whole_file(base + ".node"));
    const Index n = tokens.count("the number of points");
    const long long dim = tokens.integer("the dimension");
    if (dim != 3) tokens.fail("only 3D points are supported, dimension is " + std::to_string(dim));
    const Index attributes = tokens.count("the number of point attributes");
    const long long markers = tokens.integer("the boundary marker flag");
    if (markers != 0 && markers != 1) tokens.fail("boundary marker flag must be 0 or 1");
    reserve_bounded(out.mesh.points, n);
    for (Index i = 0; i < n; ++i) {
      const auto what = [&] { return std::string() + "point " + std::to_string(i + 1) + " of " + std::to_string(n); };
      if (i == 0) {
        first = tokens.integer([&] { return what() + " number"; });
        if (first != 0 && first != 1) tokens.fail("point numbers must start at 0 or 1, not " + std::to_string(first));
      } else {
        expect_number(tokens, first + i, what);
      }
      Point p;
      for (double& c : p) c = tokens.real(what);
      for (Index a = 0; a < attributes; ++a) tokens.real([&] { return what() + " attribute"; });
      if (markers) tokens.integer([&] { return what() + " boundary marker"; });
      out.mesh.points.push_back(p);
    }
    if (!tokens.at_end()) {
      tokens.next();
      tokens.fail("unexpected text after the " + std::to_string(n) + " points");
    }
  }
  const auto point_count = static_cast<Index>(out.mesh.points.size());
  {
    Tokens tokens(base + ".ele", read_whole_file(base + ".ele"));
    PendingIndices lines;
    lines.offset = first;
    const Index n = tokens.count("the number of tetrahedra");
    const long long nodes = tokens.integer("nodes per tetrahedron");
    if (nodes != 4 && nodes != 10) tokens.fail("nodes per tetrahedron must be 4 or 10, not " + std::to_string(nodes));
    const Index attributes = tokens.count("the number of tetrahedron attributes");
    reserve_bounded(out.mesh.tets, n);
    for (Index i = 0; i < n; ++i) {
      const auto what = [&] { return std::string() + "tetrahedron " + std::to_string(i + 1) + " of " + std::to_string(n); };
      expect_number(tokens, first + i, what);
      Tet t;
      for (Index& v : t) v = read_vertex_number(tokens, first, what);
      lines.lines.push_back(tokens.line());
      for (long long k = 4; k < nodes; ++k) read_vertex_number(tokens, first, what);
      for (Index a = 0; a < attributes; ++a) {
        const double attribute = tokens.real([&] { return what() + " attribute"; });
        if (a > 0) continue;
        if (attribute != std::floor(attribute) || std::abs(attribute) > std::numeric_limits<Index>::max())
          tokens.fail("region attribute of " + what() + " is not an integer");
        out.mesh.materials.push_back(static_cast<Index>(attribute));
      }
      out.mesh.tets.push_back(t);
    }
    if (!tokens.at_end()) {
      tokens.next();
      tokens.fail("unexpected text after the " + std::to_string(n) + " tetrahedra");
    }
    lines.check(tokens, out.mesh.tets.empty() ? nullptr : out.mesh.tets.front().data(),
                out.mesh.tets.size(), 4, point_count, "tetrahedron");
  }
  if (file_exists(base + ".face")) {
    Tokens tokens(base + ".face", read_whole_file(base + ".face"));
    PendingIndices lines;
    lines.offset = first;
    const Index n = tokens.count("the number of faces");
    const long long markers = tokens.integer("the boundary marker flag");
    if (markers != 0 && markers != 1) tokens.fail("boundary marker flag must be 0 or 1");
    reserve_bounded(out.triangles, n);
    for (Index i = 0; i < n; ++i) {
      const auto what = [&] { return std::string() + "face " + std::to_string(i + 1) + " of " + std::to_string(n); };
      expect_number(tokens, first + i, what);
      Tri f;
      for (Index& v : f) v = read_vertex_number(tokens, first, what);
      lines.lines.push_back(tokens.line());
      if (markers) {
        const long long marker = tokens.integer([&] { return what() + " boundary marker"; });
        if (marker < std::numeric_limits<Index>::min() || marker > std::numeric_limits<Index>::max())
          tokens.fail("boundary marker out of range in " + what());
        out.triangle_refs.push_back(static_cast<Index>(marker));
      }
      out.triangles.push_back(f);
    }
    if (!tokens.at_end()) {
      tokens.next();
      tokens.fail("unexpected text after the " + std::to_string(n) + " faces");
    }
    lines.check(tokens, out.triangles.empty() ? nullptr : out.triangles.front().data(),
                out.triangles.size(), 3, point_count, "face");
  }
  return out;
}

// ---------------------------------------------------------------- writing

namespace {

void append_number(std::string& s, double x) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);  // shortest exact round trip
  s.append(buf, end);
}
void append_number(std::string& s, long long x) {
  char buf[24];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  s.append(buf, end);
}

void check_before_writing(const TetMeshFile& data) {
  const auto& m = data.mesh;
  const auto n = static_cast<Index>(m.points.size());
  if (!m.materials.empty() && m.materials.size() != m.tets.size())
    throw Error(ErrorCode::invalid_argument, "materials must have one entry per tet");
  if (!data.triangle_refs.empty() && data.triangle_refs.size() != data.triangles.size())
    throw Error(ErrorCode::invalid_argument, "triangle_refs must have one entry per triangle");
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (Index v : m.tets[t])
      if (v < 0 || v >= n)
        throw Error(ErrorCode::invalid_argument, "tet " + std::to_string(t) + " has a vertex index out of range",
                    ElementKind::tet, {{static_cast<Index>(t)}});
  for (std::size_t f = 0; f < data.triangles.size(); ++f)
    for (Index v : data.triangles[f])
      if (v < 0 || v >= n)
        throw Error(ErrorCode::invalid_argument,
                    "triangle " + std::to_string(f) + " has a vertex index out of range",
                    ElementKind::face, {{static_cast<Index>(f)}});
  for (std::size_t i = 0; i < m.points.size(); ++i)
    for (double c : m.points[i])
      if (!std::isfinite(c))
        throw Error(ErrorCode::non_finite, "point " + std::to_string(i) + " is not finite",
                    ElementKind::vertex, {{static_cast<Index>(i)}});
}

// Temp file in the target's folder (so rename is atomic on one file system), then rename.
void write_atomically(const std::string& path, const std::string& content) {
  std::string temp = path + ".tmp.XXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd < 0)
    throw Error(ErrorCode::io_error, "cannot create a temporary file next to " + path + ": " + std::strerror(errno));
  auto fail = [&](const std::string& what) {
    const std::string reason = std::strerror(errno);
    ::close(fd);
    ::unlink(temp.c_str());
    throw Error(ErrorCode::io_error, what + " " + path + ": " + reason);
  };
  // mkstemp creates 0600; give the file the mode an ordinary create would.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(fd, 0666 & ~mask) != 0) fail("cannot set the mode of");
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t w = ::write(fd, content.data() + done, content.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      fail("cannot write");
    }
    done += static_cast<std::size_t>(w);
  }
  if (::fsync(fd) != 0) fail("cannot flush");
  if (::close(fd) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(temp.c_str());
    throw Error(ErrorCode::io_error, "cannot close " + path + ": " + reason);
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(temp.c_str());
    throw Error(ErrorCode::io_error, "cannot rename the temporary file to " + path + ": " + reason);
  }
}

}  // namespace

void write_medit(const std::string& path, const TetMeshFile& data) {
  check_before_writing(data);
  const auto& m = data.mesh;
  std::string s = "MeshVersionFormatted 2\nDimension 3\n\nVertices\n";
  append_number(s, static_cast<long long>(m.points.size()));
  s += '\n';
  for (const Point& p : m.points) {
    for (double c : p) {
      append_number(s, c);
      s += ' ';
    }
    s += "0\n";
  }
  if (!data.triangles.empty()) {
    s += "\nTriangles\n";
    append_number(s, static_cast<long long>(data.triangles.size()));
    s += '\n';
    for (std::size_t f = 0; f < data.triangles.size(); ++f) {
      for (Index v : data.triangles[f]) {
        append_number(s, static_cast<long long>(v) + 1);
        s += ' ';
      }
      append_number(s, static_cast<long long>(data.triangle_refs.empty() ? 0 : data.triangle_refs[f]));
      s += '\n';
    }
  }
  s += "\nTetrahedra\n";
  append_number(s, static_cast<long long>(m.tets.size()));
  s += '\n';
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    for (Index v : m.tets[t]) {
      append_number(s, static_cast<long long>(v) + 1);
      s += ' ';
    }
    append_number(s, static_cast<long long>(m.materials.empty() ? 0 : m.materials[t]));
    s += '\n';
  }
  s += "\nEnd\n";
  write_atomically(path, s);
}

void write_tetgen(const std::string& path, const TetMeshFile& data) {
  check_before_writing(data);
  const std::string base = tetgen_base(path);
  const auto& m = data.mesh;
  std::string node;
  append_number(node, static_cast<long long>(m.points.size()));
  node += " 3 0 0\n";
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    append_number(node, static_cast<long long>(i) + 1);
    for (double c : m.points[i]) {
      node += ' ';
      append_number(node, c);
    }
    node += '\n';
  }
  std::string ele;
  append_number(ele, static_cast<long long>(m.tets.size()));
  ele += m.materials.empty() ? " 4 0\n" : " 4 1\n";
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    append_number(ele, static_cast<long long>(t) + 1);
    for (Index v : m.tets[t]) {
      ele += ' ';
      append_number(ele, static_cast<long long>(v) + 1);
    }
    if (!m.materials.empty()) {
      ele += ' ';
      append_number(ele, static_cast<long long>(m.materials[t]));
    }
    ele += '\n';
  }
  write_atomically(base + ".node", node);
  write_atomically(base + ".ele", ele);
  if (!data.triangles.empty()) {
    std::string face;
    append_number(face, static_cast<long long>(data.triangles.size()));
    face += data.triangle_refs.empty() ? " 0\n" : " 1\n";
    for (std::size_t f = 0; f < data.triangles.size(); ++f) {
      append_number(face, static_cast<long long>(f) + 1);
      for (Index v : data.triangles[f]) {
        face += ' ';
        append_number(face, static_cast<long long>(v) + 1);
      }
      if (!data.triangle_refs.empty()) {
        face += ' ';
        append_number(face, static_cast<long long>(data.triangle_refs[f]));
      }
      face += '\n';
    }
    write_atomically(base + ".face", face);
  }
}

namespace {
bool has_extension(const std::string& path, const char* ext) {
  const std::size_t n = std::strlen(ext);
  return path.size() > n && equals_nocase(std::string_view(path).substr(path.size() - n), ext);
}
}  // namespace

TetMeshFile read_tet_mesh_file(const std::string& path) {
  if (has_extension(path, ".mesh")) return read_medit(path);
  if (has_extension(path, ".node") || has_extension(path, ".ele") || has_extension(path, ".face"))
    return read_tetgen(path);
  throw Error(ErrorCode::invalid_argument,
              "unknown tet mesh format of " + path + " (expected .mesh, .node or .ele)");
}

void write_tet_mesh_file(const std::string& path, const TetMeshFile& data) {
  if (has_extension(path, ".mesh")) return write_medit(path, data);
  if (has_extension(path, ".node") || has_extension(path, ".ele") || has_extension(path, ".face"))
    return write_tetgen(path, data);
  throw Error(ErrorCode::invalid_argument,
              "unknown tet mesh format of " + path + " (expected .mesh, .node or .ele)");
}

Index orient_tets_positive(TetMesh& mesh) {
  const auto n = static_cast<Index>(mesh.points.size());
  const internal::ExactRangePoints in_range(view(mesh.points), "orient_tets_positive");
  const PointsView points = in_range.view();
  std::vector<std::vector<Index>> bad;
  std::vector<Index> negative;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const Tet& k = mesh.tets[t];
    if (std::any_of(k.begin(), k.end(), [n](Index v) { return v < 0 || v >= n; })) {
      bad.push_back({static_cast<Index>(t)});
      continue;
    }
    const int s = orient3d(points[k[0]], points[k[1]], points[k[2]], points[k[3]]);
    if (s == 0) bad.push_back({static_cast<Index>(t)});
    if (s < 0) negative.push_back(static_cast<Index>(t));
  }
  if (!bad.empty()) {
    std::string names;
    for (std::size_t i = 0; i < bad.size() && i < 5; ++i) names += (i ? ", " : "") + std::to_string(bad[i][0]);
    throw Error(ErrorCode::invalid_mesh,
                std::to_string(bad.size()) + " tets are flat or use a vertex index out of range (tets " +
                    names + (bad.size() > 5 ? ", ..." : "") + ")",
                ElementKind::tet, std::move(bad));
  }
  for (Index t : negative) std::swap(mesh.tets[t][2], mesh.tets[t][3]);
  return static_cast<Index>(negative.size());
}

}  // namespace lastresort

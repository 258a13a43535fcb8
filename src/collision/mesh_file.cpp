#include "collision/mesh_file.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "common/error.h"

namespace filosim {
namespace {

class LineReader {
 public:
  LineReader(std::istream& in, std::string name, std::string key_path)
      : in_(in), name_(std::move(name)), key_path_(std::move(key_path)) {}

  // The next line split into whitespace-separated tokens; false at the end.
  bool next(std::vector<std::string>* tokens) {
    std::string line;
    if (!std::getline(in_, line)) return false;
    ++line_;
    tokens->clear();
    std::istringstream words(line.substr(0, line.find('#')));
    for (std::string w; words >> w;) tokens->push_back(w);
    return true;
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(SourceLocation{name_, line_, 0, key_path_}, message);
  }
  double number(const std::string& token) const {
    double x = 0.0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), x);
    if (ec != std::errc() || end != token.data() + token.size() || !std::isfinite(x)) {
      fail("expected a finite number, found '" + token + "'");
    }
    return x;
  }
  Vec3 point(const std::vector<std::string>& t, std::size_t first) const {
    if (t.size() < first + 3) fail("expected three coordinates after '" + t[0] + "'");
    return Vec3(number(t[first]), number(t[first + 1]), number(t[first + 2]));
  }

 private:
  std::istream& in_;
  std::string name_, key_path_;
  int line_ = 0;
};

// An OBJ face corner "v", "v/vt", "v//vn" or "v/vt/vn": the vertex index, 1-based or negative
// (counted back from the last vertex read).
int obj_index(const LineReader& reader, const std::string& token, int vertex_count) {
  const std::string head = token.substr(0, token.find('/'));
  int i = 0;
  const auto [end, ec] = std::from_chars(head.data(), head.data() + head.size(), i);
  if (ec != std::errc() || end != head.data() + head.size() || i == 0) {
    reader.fail("expected a vertex index, found '" + token + "'");
  }
  const int index = i > 0 ? i - 1 : vertex_count + i;
  if (index < 0 || index >= vertex_count) {
    reader.fail("vertex index " + head + " refers to no vertex defined before it (" +
                std::to_string(vertex_count) + " so far)");
  }
  return index;
}

void require_triangles(const TriangleSoup& soup, const std::string& name,
                       const std::string& key_path) {
  if (soup.triangles.empty()) {
    throw InputError(SourceLocation{name, 0, 0, key_path}, "the file holds no triangle");
  }
}

TriangleSoup read_ascii_stl(std::istream& in, const std::string& name,
                            const std::string& key_path) {
  LineReader reader(in, name, key_path);
  TriangleSoup soup;
  std::vector<std::string> t;
  int corners = -1;  // vertices of the open facet; -1 outside a facet
  while (reader.next(&t)) {
    if (t.empty()) continue;
    const std::string& key = t[0];
    if (key == "solid" || key == "endsolid" || key == "outer" || key == "endloop") continue;
    if (key == "facet") {
      if (corners >= 0) reader.fail("'facet' inside a facet (missing 'endfacet')");
      corners = 0;
    } else if (key == "vertex") {
      if (corners < 0 || corners >= 3) reader.fail("'vertex' outside a facet or a 4th vertex");
      soup.vertices.push_back(reader.point(t, 1));
      ++corners;
    } else if (key == "endfacet") {
      if (corners != 3) reader.fail("a facet needs exactly 3 vertices");
      const int n = static_cast<int>(soup.vertices.size());
      soup.triangles.push_back({n - 3, n - 2, n - 1});
      corners = -1;
    } else {
      reader.fail("unknown ASCII STL keyword '" + key + "'");
    }
  }
  if (corners >= 0) reader.fail("the last facet is not closed by 'endfacet'");
  return soup;
}

TriangleSoup read_binary_stl(const std::string& bytes, std::uint32_t count, const std::string& name,
                             const std::string& key_path) {
  TriangleSoup soup;
  for (std::uint32_t f = 0; f < count; ++f) {
    const std::size_t at = 84 + 50 * static_cast<std::size_t>(f) + 12;  // after the normal
    for (int c = 0; c < 3; ++c) {
      float xyz[3];
      std::memcpy(xyz, bytes.data() + at + 12 * c, sizeof xyz);
      const Vec3 v(xyz[0], xyz[1], xyz[2]);
      if (!v.allFinite()) {
        throw InputError(SourceLocation{name, 0, 0, key_path},
                         "binary STL: non-finite vertex in triangle " + std::to_string(f + 1) +
                             " (byte " + std::to_string(at + 12 * c) + ")");
      }
      soup.vertices.push_back(v);
    }
    const int n = static_cast<int>(soup.vertices.size());
    soup.triangles.push_back({n - 3, n - 2, n - 1});
  }
  return soup;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

TriangleSoup read_obj(std::istream& in, const std::string& name, const std::string& key_path) {
  LineReader reader(in, name, key_path);
  TriangleSoup soup;
  std::vector<std::string> t;
  while (reader.next(&t)) {
    if (t.empty()) continue;
    if (t[0] == "v") {
      soup.vertices.push_back(reader.point(t, 1));
    } else if (t[0] == "f") {
      if (t.size() < 4) reader.fail("a face needs at least 3 vertices");
      const int n = static_cast<int>(soup.vertices.size());
      const int first = obj_index(reader, t[1], n);
      int previous = obj_index(reader, t[2], n);
      for (std::size_t k = 3; k < t.size(); ++k) {
        const int next = obj_index(reader, t[k], n);
        soup.triangles.push_back({first, previous, next});
        previous = next;
      }
    }
    // Normals, texture coordinates, groups, materials, lines and points do not shape a surface.
  }
  require_triangles(soup, name, key_path);
  return soup;
}

TriangleSoup read_stl(std::istream& in, const std::string& name, const std::string& key_path) {
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::uint32_t count = 0;
  if (bytes.size() >= 84) std::memcpy(&count, bytes.data() + 80, sizeof count);
  TriangleSoup soup;
  if (bytes.size() >= 84 && bytes.size() == 84 + 50 * static_cast<std::size_t>(count)) {
    soup = read_binary_stl(bytes, count, name, key_path);
  } else if (bytes.find_first_not_of(" \t\r\n") != std::string::npos &&
             bytes.compare(bytes.find_first_not_of(" \t\r\n"), 5, "solid") == 0) {
    std::istringstream text(bytes);
    soup = read_ascii_stl(text, name, key_path);
  } else {
    throw InputError(SourceLocation{name, 0, 0, key_path},
                     "neither ASCII STL (starting with 'solid') nor binary STL (" +
                         std::to_string(bytes.size()) + " bytes, not 84 + 50 × " +
                         std::to_string(count) + ")");
  }
  require_triangles(soup, name, key_path);
  return soup;
}

TriangleSoup read_triangle_mesh(const std::string& path, const std::string& key_path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLocation{path, 0, 0, key_path}, "cannot open the mesh file");
  const std::string ext = lower(path.substr(path.find_last_of('.') + 1));
  if (ext == "obj") return read_obj(in, path, key_path);
  if (ext == "stl") return read_stl(in, path, key_path);
  throw InputError(SourceLocation{path, 0, 0, key_path},
                   "unknown mesh format '." + ext + "' (expected .obj or .stl)");
}

}  // namespace filosim

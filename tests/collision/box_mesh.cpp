#include "box_mesh.h"

#include <cstdint>
#include <fstream>
#include <map>
#include <stdexcept>
#include <tuple>

namespace filosim::test {

std::vector<Face> box_surface(const Vec3& lo, const Vec3& hi, int n) {
  std::vector<Face> faces;
  for (int axis = 0; axis < 3; ++axis) {
    // (u, w, axis) is right-handed, so u × w points along +axis.
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    for (const bool high : {false, true}) {
      const auto at = [&](int i, int j) {
        Vec3 p;
        p[axis] = high ? hi[axis] : lo[axis];
        p[u] = lo[u] + (hi[u] - lo[u]) * i / n;
        p[w] = lo[w] + (hi[w] - lo[w]) * j / n;
        return p;
      };
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const Vec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
          if (high) {
            faces.push_back({a, b, c});
            faces.push_back({a, c, d});
          } else {
            faces.push_back({a, c, b});
            faces.push_back({a, d, c});
          }
        }
      }
    }
  }
  return faces;
}

void write_mesh_file(const std::filesystem::path& path, const std::string& format,
                     const std::vector<Face>& faces) {
  std::ofstream out(path, std::ios::binary);
  out.precision(17);
  if (format == "obj") {
    std::map<std::tuple<double, double, double>, int> index;
    std::vector<std::array<int, 3>> corners;
    for (const Face& f : faces) {
      std::array<int, 3> c{};
      for (int k = 0; k < 3; ++k) {
        const auto [it, added] =
            index.try_emplace({f[k].x(), f[k].y(), f[k].z()}, static_cast<int>(index.size()) + 1);
        if (added) out << "v " << f[k].x() << ' ' << f[k].y() << ' ' << f[k].z() << '\n';
        c[k] = it->second;
      }
      corners.push_back(c);
    }
    for (const auto& c : corners) out << "f " << c[0] << ' ' << c[1] << ' ' << c[2] << '\n';
  } else if (format == "stl-ascii") {
    out << "solid box\n";
    for (const Face& f : faces) {
      out << " facet normal 0 0 0\n  outer loop\n";
      for (const Vec3& v : f) out << "   vertex " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
      out << "  endloop\n endfacet\n";
    }
    out << "endsolid box\n";
  } else if (format == "stl-binary") {
    out << std::string(80, ' ');
    const auto count = static_cast<std::uint32_t>(faces.size());
    out.write(reinterpret_cast<const char*>(&count), 4);
    for (const Face& f : faces) {
      float data[12] = {0, 0, 0};
      for (int k = 0; k < 3; ++k) {
        for (int d = 0; d < 3; ++d) data[3 + 3 * k + d] = static_cast<float>(f[k][d]);
      }
      out.write(reinterpret_cast<const char*>(data), sizeof data);
      out.write("\0\0", 2);
    }
  } else {
    throw std::invalid_argument("unknown mesh format " + format);
  }
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace filosim::test

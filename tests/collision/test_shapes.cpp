#include "test_shapes.h"

#include <map>
#include <utility>
#include <vector>

namespace filosim::test {

TestBody ellipsoid_body(int subdivisions, const Vec3& radii, const Vec3& centre,
                        const Mat3& rotation) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
                         {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
  std::vector<Vec3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                          {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                          {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                          {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& x : v) x.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    const auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<Vec3i> next;
    for (const Vec3i& t : f) {
      const int a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
      next.insert(next.end(), {{t[0], a, c}, {t[1], b, a}, {t[2], c, b}, {a, b, c}});
    }
    f = std::move(next);
  }
  TestBody body;
  body.positions.resize(3, static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) {
    body.positions.col(static_cast<Eigen::Index>(i)) = centre + rotation * v[i].cwiseProduct(radii);
  }
  body.surface.triangles.resize(3, static_cast<Eigen::Index>(f.size()));
  for (std::size_t i = 0; i < f.size(); ++i) {
    body.surface.triangles.col(static_cast<Eigen::Index>(i)) = f[i];
    body.surface.triangle_tet.push_back(static_cast<int>(i));
  }
  for (int i = 0; i < body.positions.cols(); ++i) body.surface.nodes.push_back(i);
  return body;
}

Mat3 random_rotation(RandomStream& r) {
  const Vec3 axis = r.unit_vector();
  return Eigen::AngleAxisd(r.uniform(0.0, 2.0 * M_PI), axis).toRotationMatrix();
}

double support(const Mat3X& positions, const Vec3& u) {
  return (u.transpose() * positions).maxCoeff();
}

Mat3X straight_chain(const Vec3& start, const Vec3& direction, int segments, double segment_um) {
  Mat3X x(3, segments + 1);
  for (int i = 0; i <= segments; ++i) x.col(i) = start + i * segment_um * direction;
  return x;
}

}  // namespace filosim::test

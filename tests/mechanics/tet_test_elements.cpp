#include "tet_test_elements.h"

#include <Eigen/LU>

namespace filosim::test {

Mat3 random_rotation(RandomStream& random) {
  Quat q(random.normal(), random.normal(), random.normal(), random.normal());
  return q.normalized().toRotationMatrix();
}

Mat34 random_rest_tet(RandomStream& random, double edge_um) {
  Mat34 x;
  x << 0.0, 1.0, 0.5, 0.5,                               //
      0.0, 0.0, std::sqrt(3.0) / 2, std::sqrt(3.0) / 6,  //
      0.0, 0.0, 0.0, std::sqrt(2.0 / 3.0);
  for (int a = 0; a < 4; ++a) {
    for (int d = 0; d < 3; ++d) x(d, a) += 0.2 * random.uniform(-1, 1);
  }
  return edge_um * random_rotation(random) * x;
}

Mat3 deformation_with_stretches(RandomStream& random, const Vec3& stretches) {
  return random_rotation(random) * stretches.asDiagonal() * random_rotation(random);
}

Mat34 deform(const Mat34& rest, const Mat3& f, const Vec3& translation) {
  return (f * rest).colwise() + translation;
}

}  // namespace filosim::test

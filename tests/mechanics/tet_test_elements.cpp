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

namespace {

// The central-difference step, 1e-5 of the shortest altitude of the rest element: smaller,
// roundoff in the energy (~1e-15 relative, through the SVD) dominates; larger, truncation does
// on slivers.
double fd_step(const TetRestData& rest) {
  double largest_face = 0.0;
  for (int skip = 0; skip < 4; ++skip) {
    Mat3 p;
    int f = 0;
    for (int a = 0; a < 4; ++a) {
      if (a != skip) p.col(f++) = rest.rest_positions.col(a);
    }
    largest_face =
        std::max(largest_face, 0.5 * (p.col(1) - p.col(0)).cross(p.col(2) - p.col(0)).norm());
  }
  return 1e-5 * 3.0 * rest.volume_um3 / largest_face;
}

}  // namespace

// Twenty random elements of each kind; every deformation also rotates and translates.
std::vector<TetSample> tet_samples() {
  RandomStream random = RandomStream(4).child("tet_element_samples");
  std::vector<TetSample> out;
  for (int s = 0; s < 20; ++s) {
    const Vec3 t(random.uniform(-5, 5), random.uniform(-5, 5), random.uniform(-5, 5));
    const Mat34 rest = random_rest_tet(random);
    const Vec3 moderate(random.uniform(0.7, 1.4), random.uniform(0.7, 1.4),
                        random.uniform(0.7, 1.4));
    const Vec3 flat(random.uniform(0.8, 1.2), random.uniform(0.8, 1.2), 1e-3);
    const Vec3 inverted(random.uniform(0.8, 1.2), random.uniform(0.8, 1.2),
                        -random.uniform(0.1, 0.5));
    for (const auto& [kind, stretches] :
         {std::pair{"moderate", moderate}, std::pair{"nearly flat", flat},
          std::pair{"inverted", inverted}}) {
      const Mat3 f = deformation_with_stretches(random, stretches);
      const TetRestData data = tet_rest_data(rest);
      out.push_back({kind, data, deform(rest, f, t), fd_step(data)});
    }
    // A sliver at rest: the fourth node 2 % of an edge above the opposite face.
    Mat34 sliver = rest;
    sliver.col(3) =
        (rest.col(0) + rest.col(1) + rest.col(2)) / 3.0 +
        0.02 * (rest.col(1) - rest.col(0)).cross(rest.col(2) - rest.col(0)).normalized();
    const Mat3 f = deformation_with_stretches(random, moderate);
    const TetRestData data = tet_rest_data(sliver);
    out.push_back({"sliver", data, deform(sliver, f, t), fd_step(data)});
  }
  return out;
}

}  // namespace filosim::test

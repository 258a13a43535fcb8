// Point location in a rest mesh against a brute-force search with volume-ratio barycentrics.
#include <gtest/gtest.h>

#include "common/random.h"
#include "render/tet_locator.h"
#include "render_fixtures.h"

namespace filosim {
namespace {

double volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).cross(c - a).dot(d - a) / 6.0;
}

// Inside tet t if the four sub-tetrahedra p makes with its faces all have volume >= 0.
bool brute_force_inside(const TetMesh& m, const Vec3& p) {
  for (Eigen::Index t = 0; t < m.tet_count(); ++t) {
    Vec3 x[4];
    for (int i = 0; i < 4; ++i) x[i] = m.rest_positions.col(m.tets(i, t));
    const double v = volume(x[0], x[1], x[2], x[3]), tol = -1e-12 * v;
    if (volume(p, x[1], x[2], x[3]) >= tol && volume(x[0], p, x[2], x[3]) >= tol &&
        volume(x[0], x[1], p, x[3]) >= tol && volume(x[0], x[1], x[2], p) >= tol) {
      return true;
    }
  }
  return false;
}

TEST(TetLocator, AgreesWithBruteForceAndReturnsTheBarycentrics) {
  const Vec3 centre(1, 2, 3), axes(3.5, 2.75, 2.0);
  const TetMesh mesh = test::ellipsoid_mesh(centre, axes, 6);
  const TetLocator locator(mesh);
  RandomStream r = RandomStream(1).child("test").child("points");
  int inside = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 p =
        centre +
        1.1 * Vec3(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)).cwiseProduct(axes);
    const TetEmbedding e = locator.locate(p);
    ASSERT_EQ(e.tet >= 0, brute_force_inside(mesh, p)) << "point " << p.transpose();
    if (e.tet < 0) continue;
    ++inside;
    Vec3 back = Vec3::Zero();
    for (int k = 0; k < 4; ++k)
      back += e.barycentric[k] * mesh.rest_positions.col(mesh.tets(k, e.tet));
    EXPECT_LE((back - p).norm(), 1e-12);
    EXPECT_NEAR(e.barycentric.sum(), 1.0, 1e-12);
  }
  EXPECT_GT(inside, 1000);
  // Mesh nodes, on faces shared by several tetrahedra and on the boundary, are inside.
  for (Eigen::Index n = 0; n < mesh.node_count(); ++n) {
    ASSERT_TRUE(locator.contains(mesh.rest_positions.col(n))) << "node " << n;
  }
}

}  // namespace
}  // namespace filosim

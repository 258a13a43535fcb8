// Volumes, centroids, canonical numbering, dihedral angles and radius–edge ratios against
// closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/random.h"
#include "geometry/mesh_quality.h"
#include "geometry/tet_mesh_measures.h"
#include "mesh_checks.h"
#include "small_meshes.h"

namespace filosim {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

TEST(TetMeshMeasures, CubeVolumeAndCentroid) {
  const TetMesh cube = test::kuhn_block(3, 0.5, Vec3(1, 2, 3));
  EXPECT_NEAR(mesh_volume(cube), 1.5 * 1.5 * 1.5, 1e-12);
  EXPECT_LT((mesh_centroid(cube) - Vec3(1.75, 2.75, 3.75)).norm(), 1e-12);
  EXPECT_NEAR(signed_tet_volume(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()), 1.0 / 6,
              1e-15);
  EXPECT_NEAR(signed_tet_volume(Vec3::Zero(), Vec3::UnitY(), Vec3::UnitX(), Vec3::UnitZ()),
              -1.0 / 6, 1e-15);
}

TEST(TetMeshMeasures, CanonicalOrderForgetsTheNumbering) {
  const TetMesh cube = test::kuhn_block(2, 1.0);
  // Renumber nodes and tets at random, and rotate each tet's indices by an even permutation.
  RandomStream r(8);
  std::vector<int> perm(static_cast<std::size_t>(cube.node_count()));
  for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = static_cast<int>(i);
  for (std::size_t i = perm.size() - 1; i > 0; --i)
    std::swap(perm[i],
              perm[static_cast<std::size_t>(r.uniform_int(0, static_cast<std::int64_t>(i)))]);
  Mat3X x(3, cube.node_count());
  for (Eigen::Index i = 0; i < cube.node_count(); ++i)
    x.col(perm[static_cast<std::size_t>(i)]) = cube.rest_positions.col(i);
  Mat4Xi t(4, cube.tet_count());
  for (Eigen::Index e = 0; e < cube.tet_count(); ++e) {
    Eigen::Vector4i v;
    for (int i = 0; i < 4; ++i) v[i] = perm[static_cast<std::size_t>(cube.tets(i, e))];
    if (e % 2) v = Eigen::Vector4i(v[1], v[0], v[3], v[2]);
    t.col(cube.tet_count() - 1 - e) = v;
  }
  const TetMesh a = canonical_tet_mesh(cube.rest_positions, cube.tets),
                b = canonical_tet_mesh(x, t);
  EXPECT_TRUE(test::identical_bytes(a, b));
  for (Eigen::Index e = 0; e < a.tet_count(); ++e) {
    EXPECT_GT(signed_tet_volume(a, e), 0);
  }
}

TEST(MeshQuality, RegularTetrahedron) {
  const Vec3 a(1, 1, 1), b(1, -1, -1), c(-1, 1, -1), d(-1, -1, 1);
  for (const double angle : dihedral_angles(a, b, c, d)) {
    EXPECT_NEAR(angle, std::acos(1.0 / 3), 1e-12);
  }
  EXPECT_NEAR(radius_edge_ratio(a, b, c, d), std::sqrt(6.0) / 4, 1e-12);
}

TEST(MeshQuality, TrirectangularCorner) {
  // At the edges through the right-angled corner the faces meet at 90°; at the others, at
  // acos(1/√3), the angle between a coordinate plane and the plane x + y + z = 1.
  const auto angles = dihedral_angles(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ());
  for (int e = 0; e < 3; ++e) {
    EXPECT_NEAR(angles[static_cast<std::size_t>(e)] * kDeg, 90.0, 1e-10);
  }
  for (int e = 3; e < 6; ++e) {
    EXPECT_NEAR(angles[static_cast<std::size_t>(e)], std::acos(1 / std::sqrt(3.0)), 1e-12);
  }
  // Circumcentre (½, ½, ½): R = √3/2, shortest edge 1.
  EXPECT_NEAR(radius_edge_ratio(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()),
              std::sqrt(3.0) / 2, 1e-12);
  const MeshQuality q = mesh_quality(test::kuhn_cube());
  EXPECT_NEAR(q.min_dihedral_deg, 45.0, 1e-9);  // Kuhn tetrahedra: 45°, 60° and 90°
  EXPECT_NEAR(q.max_dihedral_deg, 90.0, 1e-9);
  EXPECT_NEAR(q.max_radius_edge_ratio, std::sqrt(3.0) / 2, 1e-12);
}

TEST(MeshQuality, SliversAndFlatTetrahedra) {
  // Four nearly coplanar points on a square: a sliver with dihedral angles near 0 and 180°.
  const Vec3 a(0, 0, 0), b(1, 0, 0.01), c(1, 1, 0), d(0, 1, 0.01);
  const auto angles = dihedral_angles(a, b, c, d);
  EXPECT_LT(*std::min_element(angles.begin(), angles.end()) * kDeg, 3.0);
  EXPECT_GT(*std::max_element(angles.begin(), angles.end()) * kDeg, 177.0);
  EXPECT_TRUE(std::isinf(radius_edge_ratio(a, b, c, Vec3(0.5, 0.5, 0))));
}

}  // namespace
}  // namespace filosim

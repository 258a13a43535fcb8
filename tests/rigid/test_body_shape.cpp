// A rigid body's shape and mass: a convex body stays one convex hull; a rough one, whose hull
// would stand 0.26 µm above its dents, becomes a compound of convex pieces that follow its
// surface within the tolerance; the mass properties are those of the tetrahedra.
#include <gtest/gtest.h>

#include <numbers>

#include "geometry/build_geometry.h"
#include "rigid/body_inertia.h"
#include "rigid/body_shape.h"
#include "scene/loader.h"
#include "support/test_paths.h"

namespace filosim::rigid {
namespace {

Geometry scene_geometry(const std::string& scene) {
  return build_geometry(
      load_scene(std::string(::filosim::test::source_dir()) + "/scenes/" + scene));
}

Eigen::Isometry3d body_frame(const CellGeometry& cell) {
  const BodyInertia inertia = body_inertia(cell.mesh);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = inertia.principal_axes;
  pose.translation() = inertia.centroid_um;
  return pose.inverse();
}

TEST(BodyShape, AConvexBodyIsItsHull) {
  const Geometry g = scene_geometry("examples/two_cells_touching.toml");
  const BodyShape s = make_body_shape(g.cells[0], body_frame(g.cells[0]), 0.01, 0.05);
  EXPECT_EQ(s.kind, "convex hull");
  EXPECT_TRUE(s.pieces.empty());
  EXPECT_LT(s.hull_concavity_um, 1e-6);
  EXPECT_EQ(static_cast<std::size_t>(s.hull_vertices), g.cells[0].surface.nodes.size());
}

TEST(BodyShape, ARoughBodyIsDecomposedWithinTheTolerance) {
  const Geometry g = scene_geometry("paper/two_cells.toml");
  const BodyShape s = make_body_shape(g.cells[0], body_frame(g.cells[0]), 0.01, 0.05);
  std::cout << s.pieces.size() << " pieces; concavity " << s.concavity_um << " um, hull's "
            << s.hull_concavity_um << " um\n";
  EXPECT_GT(s.hull_concavity_um, 0.1);
  EXPECT_EQ(s.kind, "compound");
  EXPECT_GE(s.pieces.size(), 2u);
  EXPECT_LE(s.concavity_um, 0.05);
}

TEST(BodyInertia, IsTheTetrahedraMassProperties) {
  const Geometry g = scene_geometry("examples/two_cells_touching.toml");  // spheres of 3 µm
  const BodyInertia b = body_inertia(g.cells[0].mesh);
  EXPECT_NEAR(b.volume_um3, g.cells[0].rest_volume_um3, 1e-9 * b.volume_um3);
  EXPECT_LT((b.centroid_um - g.cells[0].rest_centroid_um).norm(), 1e-9);
  // A ball's moments, V r² · 2/5 per unit density, within the mesh's approximation.
  const double r = std::cbrt(3.0 * b.volume_um3 / (4.0 * std::numbers::pi));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(b.principal_moments_um5[i], 0.4 * b.volume_um3 * r * r,
                0.03 * 0.4 * b.volume_um3 * r * r);
  }
  EXPECT_NEAR(b.principal_axes.determinant(), 1.0, 1e-12);
}

}  // namespace
}  // namespace filosim::rigid

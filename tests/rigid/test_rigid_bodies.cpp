// Rigid bodies stay rigid: in the rigid engine a cell body driven into another keeps every
// pairwise node distance of its rest mesh to 1e-9 µm, frame after frame, while its
// filopodia stay attached at their roots.
#include <gtest/gtest.h>

#include "geometry/build_geometry.h"
#include "rigid/rigid_simulation.h"
#include "scene/loader.h"
#include "support/test_paths.h"

namespace filosim::rigid {
namespace {

double largest_distance_change(const Mat3X& rest, const Mat3X& now) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < rest.cols(); ++i) {
    for (Eigen::Index j = i + 1; j < rest.cols(); ++j) {
      const double d0 = (rest.col(i) - rest.col(j)).norm();
      const double d = (now.col(i) - now.col(j)).norm();
      worst = std::max(worst, std::abs(d - d0));
    }
  }
  return worst;
}

TEST(RigidBodies, NeverDeformWhileDrivenIntoEachOther) {
  Scene scene = load_scene(std::string(::filosim::test::source_dir()) +
                           "/scenes/examples/two_cells_touching.toml");
  scene.solver.engine = Engine::rigid;
  const Geometry geometry = build_geometry(scene);
  RigidSimulation sim(scene, geometry);
  double total_force = 0.0;
  for (int frame = 1; frame < scene.info.frames; ++frame) {
    for (int s = 0; s < scene.info.steps_per_frame; ++s)
      total_force += sim.step().total_normal_force_pn;
    const Frame f = sim.frame(frame);
    for (std::size_t c = 0; c < geometry.cells.size(); ++c) {
      EXPECT_LT(largest_distance_change(geometry.cells[c].mesh.rest_positions, f.body_positions[c]),
                1e-9)
          << "cell " << c + 1 << ", frame " << frame;
    }
  }
  // The bodies did meet (the scene drives them 1 µm into each other).
  EXPECT_GT(total_force, 0.0);
  // The roots hold within the contact distance even where filopodia are squeezed.
  EXPECT_LT(sim.totals().max_attachment_error_um, 0.01);
}

}  // namespace
}  // namespace filosim::rigid

// The paper's cells and scene (docs/scene-format.md, "the published two-cell scenario"): meshing at
// 1 µm and 0.5 µm, and a collision-free start with 12 filopodia per cell for several seeds.
// Slow (tens of seconds): the "heavy" suite.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../clearance_oracle.h"
#include "../mesh_checks.h"
#include "../scene_builders.h"
#include "geometry/body_shape.h"
#include "geometry/build_geometry.h"
#include "geometry/cell_body.h"
#include "geometry/mesh_quality.h"

namespace filosim {
namespace {

CellSpec paper_cell(int label, const Vec3& center, const Vec3& radii, double mesh_size) {
  CellSpec c = test::ellipsoid_cell(label, center, radii, mesh_size);
  c.body.roughness_amplitude_um = 0.6;
  c.body.roughness_scale_um = 3.0;
  c.filopodia = test::paper_filopodia(12);
  return c;
}

Scene paper_scene(std::uint64_t seed, double mesh_size = 1.0) {
  return test::scene_with({paper_cell(1, Vec3(13, 17, 9), Vec3(7, 5.5, 4), mesh_size),
                           paper_cell(2, Vec3(30, 18, 9), Vec3(6.5, 6, 4), mesh_size)},
                          seed);
}

// The volume of a star-shaped body, (1/3) ∮ r(u)³ dΩ, by a Fibonacci lattice on the sphere:
// an independent reference for the mesh's volume.
double star_volume(const RadialBody& body, int n = 200000) {
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double rho = std::sqrt(1.0 - z * z);
    const Vec3 u(rho * std::cos(golden * i), rho * std::sin(golden * i), z);
    sum += std::pow(body.radius(u), 3);
  }
  return 4.0 * std::numbers::pi / n * sum / 3.0;
}

class PaperCells : public ::testing::TestWithParam<double> {};

TEST_P(PaperCells, MeshesMeetTheCriteriaAndTheShapesVolume) {
  const double h = GetParam();
  const Scene s = paper_scene(1, h);
  for (const CellSpec& cell : s.cells) {
    const CellGeometry g = build_cell_body(s, cell);
    const RadialBody shape(cell.body, cell_stream(s, cell).child("roughness"));
    const double reference = star_volume(shape);
    const double error = g.rest_volume_um3 / reference - 1.0;
    RecordProperty("cell" + std::to_string(cell.label) + "_volume_error_percent",
                   std::to_string(100 * error));
    EXPECT_LT(std::abs(error), h > 0.75 ? 0.02 : 0.01) << "cell " << cell.label;
    EXPECT_TRUE(test::surface_is_closed_and_outward(g.mesh, g.surface));
    EXPECT_LE(g.quality.max_radius_edge_ratio, 2.0);
    EXPECT_GE(g.quality.min_dihedral_deg, 5.0);
    const double facet_angle = test::min_surface_angle_deg(g.mesh, g.surface);
    RecordProperty("cell" + std::to_string(cell.label) + "_min_surface_angle_deg",
                   std::to_string(facet_angle));
    // Refinement ends with every boundary facet's angles >= 25°; perturbation then slides
    // boundary vertices along the surface, which can close an angle by a degree or so.
    EXPECT_GE(facet_angle, 22.0);
    const double edge = mean_edge_length(g.mesh);
    EXPECT_GT(edge, 0.8 * h);
    EXPECT_LT(edge, 1.25 * h);
  }
}

INSTANTIATE_TEST_SUITE_P(MeshSizes, PaperCells, ::testing::Values(1.0, 0.5));

TEST(PaperScene, StartIsCollisionFreeForSeveralSeeds) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Geometry g = build_geometry(paper_scene(seed));
    ASSERT_EQ(g.filopodia.size(), 24u);
    const test::SceneGaps gaps = test::brute_force_gaps(g);
    EXPECT_GE(gaps.body_body, 0.01) << "seed " << seed;
    EXPECT_GE(gaps.filopodium_other_body, 0.01) << "seed " << seed;
    EXPECT_GE(gaps.filopodium_own_body, 0.01) << "seed " << seed;
    EXPECT_GE(gaps.filopodium_filopodium, 0.01) << "seed " << seed;
  }
}

}  // namespace
}  // namespace filosim

// CGAL meshing of generated bodies: accuracy, the quality criteria, closedness, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "geometry/body_shape.h"
#include "geometry/cell_body.h"
#include "geometry/mesh_quality.h"
#include "geometry/surface_extraction.h"
#include "geometry/tet_mesh_measures.h"
#include "mesh_checks.h"
#include "scene_builders.h"

namespace filosim {
namespace {

// The paper's first cell without roughness, at the default mesh size (1 µm).
class PaperEllipsoid : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(
        test::scene_with({test::ellipsoid_cell(1, Vec3(13, 17, 9), Vec3(7, 5.5, 4), 1.0)}));
    body_ = new CellGeometry(build_cell_body(*scene_, scene_->cells[0]));
  }
  static void TearDownTestSuite() {
    delete body_;
    delete scene_;
  }
  static Scene* scene_;
  static CellGeometry* body_;
};
Scene* PaperEllipsoid::scene_ = nullptr;
CellGeometry* PaperEllipsoid::body_ = nullptr;

TEST_F(PaperEllipsoid, VolumeIsWithinTwoPercentOfTheEllipsoid) {
  const double exact = 4.0 / 3.0 * std::numbers::pi * 7 * 5.5 * 4;
  const double error = body_->rest_volume_um3 / exact - 1.0;
  RecordProperty("volume_error_percent", std::to_string(100 * error));
  EXPECT_LT(std::abs(error), 0.02) << "relative volume error " << error;
  EXPECT_EQ(body_->rest_volume_um3, mesh_volume(body_->mesh));
  EXPECT_LT((body_->rest_centroid_um - Vec3(13, 17, 9)).norm(), 1e-12);
}

TEST_F(PaperEllipsoid, SurfaceIsClosedOutwardAndOnTheShape) {
  EXPECT_TRUE(test::surface_is_closed_and_outward(body_->mesh, body_->surface));
  EXPECT_EQ(boundary_defect(body_->mesh, body_->surface), "");
  // Before centring (a smooth ellipsoid needs none) the boundary nodes lie on the shape.
  const TetMesh raw = generated_body_mesh(*scene_, scene_->cells[0]);
  EXPECT_LT((raw.rest_positions - body_->mesh.rest_positions).cwiseAbs().maxCoeff(), 1e-3);
  const RadialBody shape(scene_->cells[0].body, RandomStream(0));
  for (const int v : body_->surface.nodes) {
    EXPECT_LT(std::abs(shape.level(raw.rest_positions.col(v))), 1e-4);
  }
  // A convex body: every outward triangle normal points away from the centre.
  const auto& x = body_->mesh.rest_positions;
  for (Eigen::Index t = 0; t < body_->surface.triangles.cols(); ++t) {
    const Vec3 a = x.col(body_->surface.triangles(0, t)), b = x.col(body_->surface.triangles(1, t)),
               c = x.col(body_->surface.triangles(2, t));
    EXPECT_GT((b - a).cross(c - a).dot((a + b + c) / 3 - Vec3(13, 17, 9)), 0.0);
  }
}

TEST_F(PaperEllipsoid, QualityCriteriaAreMet) {
  const MeshQuality q = body_->quality;
  RecordProperty("min_dihedral_deg", std::to_string(q.min_dihedral_deg));
  RecordProperty("max_radius_edge_ratio", std::to_string(q.max_radius_edge_ratio));
  EXPECT_LE(q.max_radius_edge_ratio, 2.0);
  EXPECT_GE(q.min_dihedral_deg, 5.0) << "slivers left after perturbation and exudation";
  EXPECT_LE(q.max_dihedral_deg, 170.0);
  const double facet_angle = test::min_surface_angle_deg(body_->mesh, body_->surface);
  RecordProperty("min_surface_angle_deg", std::to_string(facet_angle));
  // Refinement ends with every boundary facet's angles >= 25°; perturbation then slides
  // boundary vertices along the surface, which can close an angle by a degree or so.
  EXPECT_GE(facet_angle, 22.0);
  const double edge = mean_edge_length(body_->mesh);
  EXPECT_GT(edge, 0.8);
  EXPECT_LT(edge, 1.25);
}

TEST_F(PaperEllipsoid, SameSceneGivesIdenticalMeshBytes) {
  const CellGeometry again = build_cell_body(*scene_, scene_->cells[0]);
  EXPECT_TRUE(test::identical_bytes(again.mesh, body_->mesh));
}

TEST(MeshImplicit, SeedAndRoughnessChangeTheMesh) {
  CellSpec cell = test::ellipsoid_cell(1, Vec3::Zero(), Vec3(3, 2.5, 2), 1.0);
  cell.body.roughness_amplitude_um = 0.4;
  const Scene a = test::scene_with({cell}, 1), b = test::scene_with({cell}, 2);
  const CellGeometry ga = build_cell_body(a, a.cells[0]), gb = build_cell_body(b, b.cells[0]);
  EXPECT_FALSE(test::identical_bytes(ga.mesh, gb.mesh));
  EXPECT_TRUE(test::surface_is_closed_and_outward(ga.mesh, ga.surface));
  EXPECT_LE(ga.quality.max_radius_edge_ratio, 2.0);
  // The rough surface's nodes lie on the rough shape, not on the ellipsoid; the body is then
  // moved a little so that its centroid is body.center.
  EXPECT_LT(ga.rest_centroid_um.norm(), 1e-12);
  const TetMesh raw = generated_body_mesh(a, a.cells[0]);
  const RadialBody shape(cell.body, cell_stream(a, a.cells[0]).child("roughness"));
  double off_ellipsoid = 0.0;
  for (const int v : ga.surface.nodes) {
    const Vec3 p = raw.rest_positions.col(v);
    EXPECT_LT(std::abs(shape.level(p)), 1e-4);
    off_ellipsoid =
        std::max(off_ellipsoid, std::abs(p.cwiseQuotient(Vec3(3, 2.5, 2)).norm() - 1.0));
  }
  EXPECT_GT(off_ellipsoid, 0.05);
}

// FNV-1a over the mesh's bytes.
std::uint64_t mesh_hash(const TetMesh& m) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  const auto add = [&](const void* data, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
      h = (h ^ static_cast<const unsigned char*>(data)[i]) * 0x100000001b3ULL;
  };
  add(m.rest_positions.data(), sizeof(double) * static_cast<std::size_t>(m.rest_positions.size()));
  add(m.tets.data(), sizeof(int) * static_cast<std::size_t>(m.tets.size()));
  return h;
}

std::uint64_t rough_cell_hash() {
  CellSpec cell = test::ellipsoid_cell(1, Vec3(1, 2, 3), Vec3(3, 2.5, 2), 0.8);
  cell.body.roughness_amplitude_um = 0.4;
  const Scene s = test::scene_with({cell}, 11);
  return mesh_hash(build_cell_body(s, s.cells[0]).mesh);
}

// CGAL keeps some of its queues in containers ordered by handle addresses, which differ from
// process to process (address-space randomisation): the mesh must not depend on them. The test
// runs this binary twice more, each writing its mesh's hash.
TEST(MeshImplicit, IdenticalAcrossProcesses) {
  if (const char* out = std::getenv("FILOSIM_TEST_MESH_HASH_FILE")) {
    std::ofstream(out) << rough_cell_hash();
    return;
  }
  const std::uint64_t here = rough_cell_hash();
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  for (int run = 0; run < 2; ++run) {
    const std::string file = ::testing::TempDir() + "filosim_mesh_hash_" + std::to_string(run);
    const std::string command = "FILOSIM_TEST_MESH_HASH_FILE=" + file + " " + self +
                                " --gtest_filter=MeshImplicit.IdenticalAcrossProcesses > /dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0);
    std::uint64_t there = 0;
    std::ifstream(file) >> there;
    EXPECT_EQ(there, here) << "run " << run;
  }
}

TEST(MeshImplicit, InvalidBodiesAreInputErrorsAtTheCell) {
  CellSpec cell = test::ellipsoid_cell(3, Vec3::Zero(), Vec3(3, 2.5, 2), 1.0);
  cell.body.roughness_amplitude_um = 2.5;
  cell.where.file = "scene.toml";
  cell.where.line = 12;
  const Scene s =
      test::scene_with({test::ellipsoid_cell(1, Vec3(50, 0, 0), Vec3(1, 1, 1), 1.0),
                        test::ellipsoid_cell(2, Vec3(60, 0, 0), Vec3(1, 1, 1), 1.0), cell});
  try {
    build_cell_body(s, s.cells[2]);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics()[0].where.line, 12);
    EXPECT_NE(std::string(e.what()).find("cell 3 'cell-3'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("roughness.amplitude"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace filosim

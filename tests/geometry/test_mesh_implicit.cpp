// CGAL meshing of generated bodies: accuracy, the quality criteria, closedness, determinism.
#include <gtest/gtest.h>

#include <cmath>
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
  EXPECT_LT((body_->rest_centroid_um - Vec3(13, 17, 9)).norm(), 0.05);
}

TEST_F(PaperEllipsoid, SurfaceIsClosedOutwardAndOnTheShape) {
  EXPECT_TRUE(test::surface_is_closed_and_outward(body_->mesh, body_->surface));
  EXPECT_EQ(boundary_defect(body_->mesh, body_->surface), "");
  const RadialBody shape(scene_->cells[0].body, RandomStream(0));
  for (const int v : body_->surface.nodes) {
    EXPECT_LT(std::abs(shape.level(body_->mesh.rest_positions.col(v))), 1e-4);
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
  // The rough surface's nodes lie on the rough shape, not on the ellipsoid.
  const RadialBody shape(cell.body, cell_stream(a, a.cells[0]).child("roughness"));
  double off_ellipsoid = 0.0;
  for (const int v : ga.surface.nodes) {
    const Vec3 p = ga.mesh.rest_positions.col(v);
    EXPECT_LT(std::abs(shape.level(p)), 1e-4);
    off_ellipsoid =
        std::max(off_ellipsoid, std::abs(p.cwiseQuotient(Vec3(3, 2.5, 2)).norm() - 1.0));
  }
  EXPECT_GT(off_ellipsoid, 0.05);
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

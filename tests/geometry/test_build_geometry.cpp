// The whole scene's rest geometry: filopodia as specified, roots embedded, collision-free, and
// deterministic; impossible requests rejected naming the cells.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "clearance_oracle.h"
#include "geometry/build_geometry.h"
#include "geometry/surface_normals.h"
#include "geometry/tet_locator.h"
#include "geometry/tet_mesh_measures.h"
#include "io/vtk_xml.h"
#include "mesh_checks.h"
#include "scene_builders.h"

namespace filosim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double angle(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

// Two small rough cells 9 µm apart, 10 paper-like filopodia each.
Scene two_cells(std::uint64_t seed = 1) {
  std::vector<CellSpec> cells = {test::ellipsoid_cell(1, Vec3(0, 0, 0), Vec3(3, 2.5, 2), 1.0),
                                 test::ellipsoid_cell(2, Vec3(8, 0.5, 0), Vec3(3, 2.5, 2), 1.0)};
  for (auto& c : cells) {
    c.body.roughness_amplitude_um = 0.3;
    c.filopodia = test::paper_filopodia(10);
  }
  return test::scene_with(cells, seed);
}

class TwoCells : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { g_ = new Geometry(build_geometry(two_cells())); }
  static void TearDownTestSuite() { delete g_; }
  static Geometry* g_;
};
Geometry* TwoCells::g_ = nullptr;

TEST_F(TwoCells, LabelsAndAttributesFollowTheSpec) {
  ASSERT_EQ(g_->cells.size(), 2u);
  ASSERT_EQ(g_->filopodia.size(), 20u);
  for (std::size_t i = 0; i < 20; ++i) {
    const FilopodiumGeometry& f = g_->filopodia[i];
    EXPECT_EQ(f.label, static_cast<int>(i) + 1);
    EXPECT_EQ(f.cell, i < 10 ? 1 : 2);
    EXPECT_EQ(f.index_in_cell, static_cast<int>(i % 10));
    EXPECT_EQ(f.material, "filopodium");
    EXPECT_EQ(f.radius_um, 0.15);
    EXPECT_GE(f.tip_force_pn, 100.0);
    EXPECT_LE(f.tip_force_pn, 200.0);
    EXPECT_EQ(f.rest_rotations.size(), static_cast<std::size_t>(f.node_count()));
    double length = 0.0, turning = 0.0;
    for (Eigen::Index s = 1; s < f.node_count(); ++s) {
      const double ds = (f.rest_positions.col(s) - f.rest_positions.col(s - 1)).norm();
      length += ds;
      EXPECT_GT(ds, 0.2);
      EXPECT_LT(ds, 0.3);
      turning += angle(f.rest_rotations[static_cast<std::size_t>(s - 1)] * Vec3::UnitX(),
                       f.rest_rotations[static_cast<std::size_t>(s)] * Vec3::UnitX());
    }
    EXPECT_GE(length, 0.99);  // chords of an arc of 1–2.5 µm
    EXPECT_LE(length, 2.5);
    EXPECT_LE(turning, 40 * kDeg + 1e-9);
  }
}

TEST_F(TwoCells, RootsAreEmbeddedInBoundaryTetsAndSpaced) {
  for (const FilopodiumGeometry& f : g_->filopodia) {
    const CellGeometry& body = g_->cells[static_cast<std::size_t>(f.cell - 1)];
    const TetEmbedding& e = f.root_embedding;
    EXPECT_NEAR(e.barycentric.sum(), 1.0, 1e-15);
    EXPECT_GE(e.barycentric.minCoeff(), 0.0);
    EXPECT_EQ(e.barycentric.minCoeff(), 0.0);  // on the face opposite one vertex
    EXPECT_NE(std::find(body.surface.triangle_tet.begin(), body.surface.triangle_tet.end(), e.tet),
              body.surface.triangle_tet.end());
    const Vec3 root = embedded_position(body.mesh.rest_positions, body.mesh.tets, e);
    EXPECT_LT((root - f.rest_positions.col(0)).norm(), 1e-12);
    for (const FilopodiumGeometry& o : g_->filopodia) {
      if (o.cell == f.cell && o.label != f.label) {
        EXPECT_GE((o.rest_positions.col(0) - root).norm(), 1.0);
      }
    }
  }
}

TEST_F(TwoCells, StartIsCollisionFree) {
  const test::SceneGaps gaps = test::brute_force_gaps(*g_);
  const double d = 0.01;
  RecordProperty("min_filopodium_filopodium_gap_um", std::to_string(gaps.filopodium_filopodium));
  EXPECT_GE(gaps.body_body, d);
  EXPECT_GE(gaps.filopodium_other_body, d);
  EXPECT_GE(gaps.filopodium_own_body, d);
  EXPECT_GE(gaps.filopodium_filopodium, d);
}

TEST_F(TwoCells, SameSceneGivesIdenticalGeometry) {
  const Geometry again = build_geometry(two_cells());
  ASSERT_EQ(again.filopodia.size(), g_->filopodia.size());
  for (std::size_t c = 0; c < 2; ++c) {
    EXPECT_TRUE(test::identical_bytes(again.cells[c].mesh, g_->cells[c].mesh));
  }
  for (std::size_t i = 0; i < again.filopodia.size(); ++i) {
    const auto &a = again.filopodia[i], &b = g_->filopodia[i];
    ASSERT_EQ(a.node_count(), b.node_count());
    EXPECT_EQ(std::memcmp(a.rest_positions.data(), b.rest_positions.data(),
                          sizeof(double) * static_cast<std::size_t>(a.rest_positions.size())),
              0);
    for (std::size_t k = 0; k < a.rest_rotations.size(); ++k) {
      EXPECT_EQ(a.rest_rotations[k].coeffs(), b.rest_rotations[k].coeffs());
    }
    EXPECT_EQ(a.root_embedding.tet, b.root_embedding.tet);
    EXPECT_EQ(a.tip_force_pn, b.tip_force_pn);
  }
  const Geometry other_seed = build_geometry(two_cells(2));
  EXPECT_FALSE(test::identical_bytes(other_seed.cells[0].mesh, g_->cells[0].mesh));
}

TEST_F(TwoCells, AddingACellChangesNoOtherCell) {
  Scene three = two_cells();
  CellSpec third = test::ellipsoid_cell(3, Vec3(4, 7, 0), Vec3(2, 2, 2), 1.0);
  third.filopodia = test::paper_filopodia(6);
  three.cells.push_back(third);
  const Geometry g3 = build_geometry(three);
  ASSERT_EQ(g3.filopodia.size(), 26u);
  for (std::size_t c = 0; c < 2; ++c) {
    EXPECT_TRUE(test::identical_bytes(g3.cells[c].mesh, g_->cells[c].mesh));
  }
  for (std::size_t i = 0; i < 20; ++i) {
    EXPECT_EQ(g3.filopodia[i].rest_positions, g_->filopodia[i].rest_positions);
  }
  EXPECT_GE(test::brute_force_gaps(g3).filopodium_other_body, 0.01);
}

TEST(BuildGeometry, DirectionsFollowTheNormalWithinSpread) {
  CellSpec c = test::ellipsoid_cell(1, Vec3(1, 2, 3), Vec3(3, 3, 3), 0.7);
  c.filopodia = test::paper_filopodia(12);
  c.filopodia.bend_rad = {0.0, 0.0};
  const Geometry g = build_geometry(test::scene_with({c}));
  for (const auto& f : g.filopodia) {
    const Vec3 radial = (f.rest_positions.col(0) - Vec3(1, 2, 3)).normalized();
    const Vec3 tangent = f.rest_rotations[0] * Vec3::UnitX();
    EXPECT_LE(angle(tangent, radial), 20 * kDeg + 3 * kDeg);  // + the mesh's faceting
    EXPECT_LT(
        (f.rest_positions.col(f.node_count() - 1) - f.rest_positions.col(0) -
         tangent * (f.rest_positions.col(f.node_count() - 1) - f.rest_positions.col(0)).norm())
            .norm(),
        1e-12);
  }
}

TEST(BuildGeometry, ExplicitFilopodiaStartOnTheirRayAndComeLast) {
  CellSpec c = test::ellipsoid_cell(1, Vec3(0, 0, 0), Vec3(3, 2.5, 2), 1.0);
  c.filopodia = test::paper_filopodia(3);
  ExplicitFilopodiumSpec e;
  e.direction = Vec3(1, 1, 0);
  e.length_um = 2.0;
  e.radius_um = 0.2;
  e.bend_rad = 30 * kDeg;
  e.material = "stiff";
  c.explicit_filopodia = {e, e};
  c.explicit_filopodia[1].direction = Vec3(0, -1, 1);
  const Geometry g = build_geometry(test::scene_with({c}));
  ASSERT_EQ(g.filopodia.size(), 5u);
  for (int k = 0; k < 2; ++k) {
    const FilopodiumGeometry& f = g.filopodia[static_cast<std::size_t>(3 + k)];
    EXPECT_EQ(f.label, 4 + k);
    EXPECT_EQ(f.index_in_cell, 3 + k);
    EXPECT_EQ(f.material, "stiff");
    EXPECT_EQ(f.radius_um, 0.2);
    const Vec3 dir = c.explicit_filopodia[static_cast<std::size_t>(k)].direction.normalized();
    const Vec3 ray = f.rest_positions.col(0) - g.cells[0].rest_centroid_um;
    EXPECT_LT(ray.normalized().cross(dir).norm(), 1e-9);
    EXPECT_GT(ray.dot(dir), 0.0);
    EXPECT_LT(((f.rest_rotations[0] * Vec3::UnitX()) - dir).norm(), 1e-12);
  }
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(g.filopodia[i].material, "filopodium");
  }
}

TEST(BuildGeometry, NoFilopodiaWhenTheEffectIsOff) {
  Scene s = two_cells();
  s.effects.filopodia = false;
  EXPECT_TRUE(build_geometry(s).filopodia.empty());
}

std::string error_of(const Scene& s, std::vector<Diagnostic>* diagnostics = nullptr) {
  try {
    build_geometry(s);
  } catch (const InputError& e) {
    if (diagnostics) *diagnostics = e.diagnostics();
    return e.what();
  }
  return "no error";
}

TEST(BuildGeometry, OverlappingCellsAreRejectedNamingBoth) {
  std::vector<CellSpec> cells = {test::ellipsoid_cell(1, Vec3(0, 0, 0), Vec3(3, 2.5, 2), 1.0),
                                 test::ellipsoid_cell(2, Vec3(5, 0, 0), Vec3(3, 2.5, 2), 1.0)};
  cells[0].where = {"scene.toml", 20, 1, "cell[1]"};
  cells[1].where = {"scene.toml", 31, 1, "cell[2]"};
  std::vector<Diagnostic> d;
  const std::string m = error_of(test::scene_with(cells), &d);
  EXPECT_NE(m.find("cell 2 'cell-2' overlaps cell 1 'cell-1'"), std::string::npos) << m;
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].where.line, 31);
  EXPECT_EQ(d[1].where.line, 20);
  // Without locations, still by label and name.
  cells[0].where = {};
  cells[1].where = {};
  error_of(test::scene_with(cells), &d);
  EXPECT_EQ(d[0].where.key_path, "cell[2]");
  EXPECT_EQ(d[1].where.key_path, "cell[1]");
  // One body inside another.
  const std::string inside = error_of(
      test::scene_with({test::ellipsoid_cell(1, Vec3::Zero(), Vec3(4, 4, 4), 1.0),
                        test::ellipsoid_cell(2, Vec3(0.5, 0, 0), Vec3(1.5, 1.5, 1.5), 1.0)}));
  EXPECT_NE(inside.find("one lies inside the other"), std::string::npos) << inside;
}

TEST(BuildGeometry, ALaterBodyOnAnEarlierFilopodiumIsRejected) {
  CellSpec a = test::ellipsoid_cell(1, Vec3(0, 0, 0), Vec3(2, 2, 2), 1.0);
  ExplicitFilopodiumSpec e;
  e.direction = Vec3::UnitX();
  e.length_um = 2.5;
  e.radius_um = 0.15;
  a.explicit_filopodia = {e};
  const CellSpec b = test::ellipsoid_cell(2, Vec3(5.5, 0, 0), Vec3(1.5, 1.5, 1.5), 1.0);
  const std::string m = error_of(test::scene_with({a, b}));
  EXPECT_NE(m.find("cell 2 'cell-2' overlaps cell 1 'cell-1'"), std::string::npos) << m;
  EXPECT_NE(m.find("filopodium 1 of cell 1"), std::string::npos) << m;
}

TEST(BuildGeometry, FilopodiaThatCannotFitAreRejectedNamingTheCells) {
  CellSpec small = test::ellipsoid_cell(1, Vec3(0, 0, 0), Vec3(2, 2, 2), 1.0);
  small.filopodia = test::paper_filopodia(80);
  small.where = {"scene.toml", 7, 1, "cell[1]"};
  std::vector<Diagnostic> d;
  const std::string m = error_of(test::scene_with({small}), &d);
  EXPECT_NE(m.find("cell 1 'cell-1': filopodium"), std::string::npos) << m;
  EXPECT_NE(m.find("min_spacing"), std::string::npos) << m;
  EXPECT_EQ(d[0].where.line, 7);
  // An explicit filopodium aimed into the neighbour it cannot avoid.
  CellSpec b = test::ellipsoid_cell(2, Vec3(4.6, 0, 0), Vec3(2, 2, 2), 1.0);
  ExplicitFilopodiumSpec e;
  e.direction = -Vec3::UnitX();
  e.length_um = 2.0;
  e.radius_um = 0.15;
  b.explicit_filopodia = {e};
  const std::string blocked = error_of(
      test::scene_with({test::ellipsoid_cell(1, Vec3::Zero(), Vec3(2, 2, 2), 1.0), b}), &d);
  EXPECT_NE(blocked.find("cell 2 'cell-2': explicit filopodium 1"), std::string::npos) << blocked;
  EXPECT_NE(blocked.find("body of cell 1 'cell-1'"), std::string::npos) << blocked;
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[1].where.key_path, "cell[1]");
}

TEST(BuildGeometry, FilopodiaInANarrowGapAreResampledInTheLaterCell) {
  // 0.8 µm between the bodies: many 1–2.5 µm filopodia of cell 2 first aim into cell 1.
  std::vector<CellSpec> cells = {
      test::ellipsoid_cell(1, Vec3(0, 0, 0), Vec3(2.5, 2.5, 2.5), 1.0),
      test::ellipsoid_cell(2, Vec3(5.8, 0, 0), Vec3(2.5, 2.5, 2.5), 1.0)};
  cells[0].filopodia = test::paper_filopodia(8);
  cells[1].filopodia = test::paper_filopodia(8);
  const Geometry g = build_geometry(test::scene_with(cells, 3));
  const test::SceneGaps gaps = test::brute_force_gaps(g);
  EXPECT_GE(gaps.filopodium_other_body, 0.01);
  EXPECT_GE(gaps.filopodium_filopodium, 0.01);
  EXPECT_GE(gaps.body_body, 0.01);
}

TEST(BuildGeometry, ImportedMeshIsRotatedAboutItsCentroidAndMovedToTheCentre) {
  const Scene made =
      test::scene_with({test::ellipsoid_cell(1, Vec3(1, 1, 1), Vec3(3, 2, 1.5), 1.0)});
  const Geometry original = build_geometry(made);
  const auto file = std::filesystem::path(::testing::TempDir()) / "filosim_import_body.vtu";
  write_vtu_tetrahedra(file, original.cells[0].mesh.rest_positions, original.cells[0].mesh.tets, {},
                       {});
  CellSpec c = test::ellipsoid_cell(1, Vec3(20, -4, 6), Vec3::Zero(), 1.0);
  c.body.shape = BodyShape::mesh;
  c.body.file = file.string();
  c.body.orientation_rad = Vec3(0, 0, 90 * kDeg);
  const Geometry g = build_geometry(test::scene_with({c}));
  EXPECT_LT((g.cells[0].rest_centroid_um - Vec3(20, -4, 6)).norm(), 1e-12);
  EXPECT_NEAR(g.cells[0].rest_volume_um3, original.cells[0].rest_volume_um3, 1e-9);
  EXPECT_EQ(g.cells[0].mesh.tets, original.cells[0].mesh.tets);
  // The long axis (x, 3 µm) now lies along y.
  const Mat3X& x = g.cells[0].mesh.rest_positions;
  EXPECT_NEAR(x.row(1).maxCoeff() - x.row(1).minCoeff(), 6.0, 0.1);
  EXPECT_NEAR(x.row(0).maxCoeff() - x.row(0).minCoeff(), 4.0, 0.1);
  // An unreadable file names the file and the cell.
  c.body.file = "/nonexistent/body.msh";
  std::vector<Diagnostic> d;
  const std::string m = error_of(test::scene_with({c}), &d);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].where.file, "/nonexistent/body.msh");
  EXPECT_NE(d[1].message.find("cell 1 'cell-1': cannot use body.file"), std::string::npos) << m;
}

}  // namespace
}  // namespace filosim

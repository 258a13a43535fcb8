// The interpenetration audit and the mesh reader it stands on, against closed forms: boxes and
// capsules at known gaps and overlaps, a deepest point inside a triangle (not at a vertex), a
// body inside another, and the pipeline's VTK writer read back.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/vtk_xml.h"
#include "support/audit_body.h"
#include "support/audit_geometry.h"
#include "support/interpenetration_audit.h"
#include "support/vtk_xml_reader.h"

namespace filosim::test {
namespace {

// The box [lo, hi] as six positive tetrahedra (Kuhn's subdivision of the cube).
AuditBody box_body(int cell, const Vec3& lo, const Vec3& hi) {
  AuditBody b;
  b.cell = cell;
  b.nodes.resize(3, 8);
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                      (i & 4) ? hi.z() : lo.z());
    b.nodes.col(i) = corner;
  }
  const int paths[6][3] = {{1, 2, 4}, {1, 4, 2}, {2, 1, 4}, {2, 4, 1}, {4, 1, 2}, {4, 2, 1}};
  b.tets.resize(4, 6);
  for (int t = 0; t < 6; ++t) {
    const int v1 = paths[t][0], v2 = v1 | paths[t][1], v3 = 7;
    Eigen::Vector4i tet(0, v1, v2, v3);
    const Vec3 a = b.nodes.col(tet[0]);
    if ((Vec3(b.nodes.col(tet[1])) - a)
            .cross(Vec3(b.nodes.col(tet[2])) - a)
            .dot(Vec3(b.nodes.col(tet[3])) - a) < 0)
      std::swap(tet[1], tet[2]);
    b.tets.col(t) = tet;
  }
  return b;
}

AuditChain chain(int cell, int label, double radius, std::initializer_list<Vec3> points) {
  AuditChain c;
  c.cell = cell;
  c.label = label;
  c.radius_um = radius;
  c.nodes.resize(3, static_cast<Eigen::Index>(points.size()));
  Eigen::Index i = 0;
  for (const Vec3& p : points) c.nodes.col(i++) = p;
  return c;
}

double only_distance(const AuditFrame& f, const std::string& pair_class) {
  const auto pairs = audit_frame(f);
  double d = std::numeric_limits<double>::infinity();
  int n = 0;
  for (const auto& p : pairs) {
    if (p.pair_class == pair_class) {
      d = p.distance_um;
      ++n;
    }
  }
  EXPECT_EQ(n, 1) << pair_class;
  return d;
}

TEST(AuditGeometry, BoxSurfaceIsClosedAndOutward) {
  const AuditBody b = box_body(1, Vec3::Zero(), Vec3::Ones());
  const Mat3Xi t = boundary_triangles(b.tets);
  ASSERT_EQ(t.cols(), 12);
  const Vec3 centre(0.5, 0.5, 0.5);
  for (Eigen::Index k = 0; k < t.cols(); ++k) {
    const Vec3 p0 = b.nodes.col(t(0, k)), p1 = b.nodes.col(t(1, k)), p2 = b.nodes.col(t(2, k));
    EXPECT_GT((p1 - p0).cross(p2 - p0).dot(p0 - centre), 0.0);
  }
}

TEST(AuditGeometry, PrimitiveDistancesMatchClosedForms) {
  EXPECT_NEAR(segment_segment_distance({0, 0, 0}, {1, 0, 0}, {0.5, -1, 0.3}, {0.5, 1, 0.3}), 0.3,
              1e-15);
  EXPECT_NEAR(segment_segment_distance({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}), 1.0, 1e-15);
  EXPECT_NEAR(point_triangle_distance({0.2, 0.2, -0.7}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}), 0.7,
              1e-15);
  EXPECT_NEAR(point_triangle_distance({2, 0, 0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}), 1.0, 1e-15);
  EXPECT_EQ(
      segment_triangle_distance({0.2, 0.2, -1}, {0.2, 0.2, 1}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}),
      0.0);
  EXPECT_NEAR(triangle_triangle_distance({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, 0.4},
                                         {1, 1, 0.4}, {0.2, 1, 2}),
              0.4, 1e-15);
}

TEST(InterpenetrationAudit, SeparatedBoxesGiveTheirExactGap) {
  AuditFrame f;
  f.bodies = {box_body(1, Vec3::Zero(), Vec3::Ones()),
              box_body(2, Vec3(1.013, 0.3, 0.2), Vec3(2.013, 1.3, 1.2))};
  EXPECT_NEAR(only_distance(f, "body-body"), 0.013, 1e-12);
  // Edge against edge: the gap is the diagonal of the two offsets.
  f.bodies[1] = box_body(2, Vec3(1.03, 1.04, 0.1), Vec3(2, 2, 0.9));
  EXPECT_NEAR(only_distance(f, "body-body"), 0.05, 1e-12);
}

TEST(InterpenetrationAudit, OverlappingBoxesGiveTheOverlapDepth) {
  AuditFrame f;
  f.bodies = {box_body(1, Vec3::Zero(), Vec3::Ones()),
              box_body(2, Vec3(0.97, 0.3, 0.2), Vec3(1.97, 1.3, 1.2))};
  EXPECT_NEAR(only_distance(f, "body-body"), -0.03, 1e-3);
}

TEST(InterpenetrationAudit, BodyInsideAnotherIsPenetration) {
  AuditFrame f;
  f.bodies = {box_body(1, Vec3::Zero(), Vec3::Ones()),
              box_body(2, Vec3::Constant(0.4), Vec3::Constant(0.6))};
  EXPECT_NEAR(only_distance(f, "body-body"), -0.4, 1e-3);
}

TEST(InterpenetrationAudit, DeepestPointInsideATriangleIsFound) {
  const AuditBody cube = box_body(1, Vec3::Zero(), Vec3::Ones());
  const IndexedBody body(cube);
  // Every vertex is outside the cube; the triangle's deepest point is the cube's centre.
  const Vec3 a0(-1, -1, 0.5), a1(3, -1, 0.5), a2(-1, 3, 0.5);
  for (const Vec3& v : {a0, a1, a2}) EXPECT_GT(body.signed_distance(v), 0.0);
  double best = 0.0;
  body.minimise_over_triangle(a0, a1, a2, 1e-4, best);
  EXPECT_NEAR(best, -0.5, 1e-4);
  best = 0.0;
  body.minimise_over_segment(Vec3(-1, 0.5, 0.3), Vec3(2, 0.5, 0.3), 1e-4, best);
  EXPECT_NEAR(best, -0.3, 1e-4);
}

TEST(InterpenetrationAudit, CapsulesAgainstBodiesAndCapsules) {
  AuditFrame f;
  f.bodies = {box_body(1, Vec3::Zero(), Vec3::Ones())};
  // Parallel to the top face, 0.2 above it, radius 0.15: gap 0.05.
  f.chains = {chain(2, 7, 0.15, {{0.2, 0.5, 1.2}, {0.5, 0.5, 1.2}, {0.8, 0.5, 1.2}})};
  EXPECT_NEAR(only_distance(f, "body-filopodium"), 0.05, 1e-12);
  // Its tip 0.1 deep in the top face: the tube reaches 0.25 into the body.
  f.chains = {chain(2, 7, 0.15, {{0.5, 0.5, 1.5}, {0.5, 0.5, 1.2}, {0.5, 0.5, 0.9}})};
  EXPECT_NEAR(only_distance(f, "body-filopodium"), -0.25, 1e-3);
  // Of the body's own cell, beyond its first segment: the same depth, as a self pair.
  f.chains[0].cell = 1;
  EXPECT_NEAR(only_distance(f, "self"), -0.25, 1e-3);
  // Rooted on the top face and leaving it along the normal: only the root segment touches.
  f.chains = {chain(1, 7, 0.15, {{0.5, 0.5, 1.0}, {0.5, 0.5, 1.25}, {0.5, 0.5, 1.5}})};
  EXPECT_NEAR(only_distance(f, "self"), 0.1, 1e-12);
  // Crossing axes 0.25 apart, radii 0.15 and 0.1: touching.
  f.bodies.clear();
  f.chains = {chain(1, 1, 0.15, {{0, 0, 0}, {1, 0, 0}}),
              chain(2, 2, 0.1, {{0.5, -1, 0.25}, {0.5, 1, 0.25}})};
  EXPECT_NEAR(only_distance(f, "filopodium-filopodium"), 0.0, 1e-15);
  // Two filopodia of one cell are a self pair.
  f.chains[1].cell = 1;
  EXPECT_NEAR(only_distance(f, "self"), 0.0, 1e-15);
}

TEST(VtkXmlReader, ReadsThePipelinesMeshFilesInBothEncodings) {
  const auto dir = std::filesystem::temp_directory_path() / "filosim_test_vtk_reader";
  std::filesystem::create_directories(dir);
  const AuditBody b = box_body(3, Vec3(0.1, 0.2, 0.3), Vec3(1.7, 1.1, 2.9));
  const VtkArray label{"cell_label", MatX::Constant(1, 8, 3.0), true};
  for (const VtkEncoding e : {VtkEncoding::ascii, VtkEncoding::base64}) {
    const auto vtu = dir / "cells.vtu";
    write_vtu_tetrahedra(vtu, b.nodes, b.tets, {label}, {}, e);
    const VtkPiece piece = read_vtk_piece(vtu);
    EXPECT_EQ(piece.points, b.nodes);
    ASSERT_EQ(piece.cells.size(), 6u);
    for (std::size_t t = 0; t < 6; ++t) {
      EXPECT_EQ(piece.cell_types[t], 10);
      for (int k = 0; k < 4; ++k)
        EXPECT_EQ(piece.cells[t][static_cast<std::size_t>(k)],
                  b.tets(k, static_cast<Eigen::Index>(t)));
    }
    EXPECT_EQ(piece.point_data.at("cell_label"), label.values);

    const auto vtp = dir / "filopodia.vtp";
    Mat3X points(3, 5);
    points << 0.1, 1.0 / 3.0, 2.5, -4.25, 1e-7, 3.0, 2.0, 1.0, 0.0, -1.0, 9.75, 8.5, 7.25, 6.0, 5.0;
    write_vtp_polylines(vtp, points, {2, 3}, {VtkArray{"radius_um", MatX::Constant(1, 5, 0.15)}},
                        e);
    const VtkPiece lines = read_vtk_piece(vtp);
    EXPECT_EQ(lines.points, points);
    ASSERT_EQ(lines.cells.size(), 2u);
    EXPECT_EQ(lines.cells[1], (std::vector<long>{2, 3, 4}));
    EXPECT_EQ(lines.point_data.at("radius_um"), MatX::Constant(1, 5, 0.15));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace filosim::test

// Ground-truth masks: fidelity against the mesh's own volume, filopodium voxels near their
// centrelines, one owner per voxel, the tie rule, and the tip's voxel of a filopodium that
// reaches out of its body by less than a voxel. (Thin filopodia: test_thin_filopodium_masks.cpp.)
#include <gtest/gtest.h>

#include <set>

#include "geometry/closest_points.h"
#include "geometry/surface_extraction.h"
#include "geometry/tet_mesh_measures.h"
#include "render/label_raster.h"
#include "render_fixtures.h"

namespace filosim {
namespace {

// A cell with its boundary, which the tie rule measures depths against.
CellGeometry cell_with_surface(int label, TetMesh mesh) {
  CellGeometry c = test::make_cell(label, std::move(mesh));
  c.surface = extract_surface(c.mesh);
  return c;
}

VoxelGridGeometry grid(const Vec3& origin, double voxel, const Vec3i& size) {
  VoxelGridGeometry g;
  g.origin_um = origin;
  g.voxel_size_um = Vec3::Constant(voxel);
  g.size = size;
  return g;
}

TEST(LabelRaster, SphereVoxelVolumeWithinOnePercentOfTheMesh) {
  // R / v = 20 on an isotropic grid.
  const double radius = 4.0, voxel = 0.2;
  Geometry g;
  g.cells.push_back(
      cell_with_surface(1, test::ellipsoid_mesh(Vec3(5, 5, 5), Vec3::Constant(radius), 16)));
  const LabelMasks m =
      rasterize_labels(g, rest_frame(g), grid(Vec3::Zero(), voxel, Vec3i(50, 50, 50)));
  long count = 0;
  for (auto l : m.cells.values()) count += l == 1;
  const double voxels = count * voxel * voxel * voxel;
  const double mesh = mesh_volume(g.cells[0].mesh);
  EXPECT_NEAR(voxels / mesh, 1.0, 0.01) << voxels << " vs " << mesh;
  EXPECT_EQ(m.tie_voxels, 0);
}

// A cube of edge 0.7 µm split into the six tetrahedra around its diagonal (Kuhn), on a grid of
// 0.07 µm whose voxel centres lie on the split's inner faces (x = y, y = z, x = z) and on the
// diagonal itself, with coordinates that are not exact in binary: every centre in the cube is
// in some tetrahedron, so the mask holds exactly the 10³ centres, none lost between two of them.
TEST(LabelRaster, NoVoxelCentreFallsBetweenTetrahedraThatShareAFace) {
  const double edge = 0.7, voxel = 0.07, corner = 0.35;
  TetMesh mesh;
  mesh.rest_positions.resize(3, 8);
  for (int n = 0; n < 8; ++n) {
    mesh.rest_positions.col(n) =
        Vec3::Constant(corner) + edge * Vec3(n & 1, (n >> 1) & 1, (n >> 2) & 1);
  }
  // Node 0 to node 7 through one axis step at a time, each order of the three axes a tetrahedron.
  const int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  mesh.tets.resize(4, 6);
  for (int t = 0; t < 6; ++t) {
    int node = 0;
    mesh.tets(0, t) = 0;
    for (int s = 0; s < 3; ++s) {
      node |= 1 << orders[t][s];
      mesh.tets(s + 1, t) = node;
    }
    const auto x = [&](int a) { return Vec3(mesh.rest_positions.col(mesh.tets(a, t))); };
    Mat3 ds;
    ds << x(1) - x(0), x(2) - x(0), x(3) - x(0);
    if (ds.determinant() < 0) std::swap(mesh.tets(1, t), mesh.tets(2, t));
  }
  Geometry g;
  g.cells.push_back(cell_with_surface(1, mesh));
  // The grid starts a voxel before the cube: centres 1..10 along each axis lie in it, 0 and 11
  // outside.
  const LabelMasks m = rasterize_labels(
      g, rest_frame(g), grid(Vec3::Constant(corner - voxel), voxel, Vec3i(12, 12, 12)));
  long count = 0, on_diagonal_planes = 0;
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 12; ++i) {
        const bool in = m.cells(i, j, k) == 1;
        count += in;
        on_diagonal_planes += in && (i == j || j == k || i == k);
      }
  EXPECT_EQ(count, 1000);
  EXPECT_EQ(on_diagonal_planes, 1000 - 10 * 9 * 8);  // all but the centres with i, j, k distinct
}

TEST(LabelRaster, FilopodiumVoxelsHugTheCentrelineAndSkipTheBody) {
  Geometry g;
  g.cells.push_back(
      cell_with_surface(1, test::box_mesh(Vec3(0, 0, 0), Vec3(2, 2, 2), Vec3i(2, 2, 2))));
  const Mat3X nodes = test::straight_nodes(Vec3(1, 1, 1.5), Vec3(1, 1, 5), 7);
  g.filopodia.push_back(test::make_filopodium(1, 1, 0, nodes, 0.3));
  const double voxel = 0.05;  // r / v = 6
  const VoxelGridGeometry gr = grid(Vec3::Zero(), voxel, Vec3i(60, 60, 120));
  const LabelMasks m = rasterize_labels(g, rest_frame(g), gr);
  long fil = 0;
  const double limit = 0.3 + voxel * std::sqrt(3.0);
  for (int k = 0; k < gr.size.z(); ++k)
    for (int j = 0; j < gr.size.y(); ++j)
      for (int i = 0; i < gr.size.x(); ++i) {
        const auto v = static_cast<std::size_t>(gr.linear_index(i, j, k));
        if (m.filopodia[v] == 0) continue;
        ++fil;
        const Vec3 p = gr.origin_um + (Vec3(i, j, k).array() + 0.5).matrix() * voxel;
        const double d =
            closest_segment_segment(p, p, nodes.col(0), nodes.col(nodes.cols() - 1)).distance;
        EXPECT_LE(d, limit);
        EXPECT_GT(p.z(), 2.0);  // not inside the body
        EXPECT_EQ(m.cells[v], 1);
      }
  // The tube outside the body: about π r² × 3 um (+ the rounded tip).
  const double expected = M_PI * 0.09 * 3.0 + 2.0 / 3.0 * M_PI * 0.027;
  EXPECT_NEAR(fil * voxel * voxel * voxel, expected, 0.05 * expected);
}

TEST(LabelRaster, TwoCellsOverlappingByAVoxelKeepOneOwnerEach) {
  Geometry g;
  g.cells.push_back(
      cell_with_surface(1, test::box_mesh(Vec3(0, 0, 0), Vec3(1.05, 1, 1), Vec3i(2, 2, 2))));
  g.cells.push_back(
      cell_with_surface(2, test::box_mesh(Vec3(0.95, 0, 0), Vec3(2, 1, 1), Vec3i(2, 2, 2))));
  const LabelMasks m =
      rasterize_labels(g, rest_frame(g), grid(Vec3::Zero(), 0.1, Vec3i(20, 10, 10)));
  // Voxel centres at x = 0.95 .. 1.05 lie in both boxes: the one deeper inside keeps each.
  EXPECT_GT(m.tie_voxels, 0);
  const VoxelGridGeometry gr = grid(Vec3::Zero(), 0.1, Vec3i(20, 10, 10));
  for (int i = 0; i < 20; ++i) {
    const int label = m.cells[static_cast<std::size_t>(gr.linear_index(i, 5, 5))];
    EXPECT_EQ(label, i < 10 ? 1 : 2) << "column " << i;
  }
}

// The paper's voxel (0.126 x 0.126 x 1.0 um) and a body whose top, z = 5.6 um, lies above the
// centres z = 5.5 of its voxel layer: a filopodium whose tip is 0.1 um out of the body has no
// voxel centre outside it, and gets its tip's voxel; one whose tip stays inside gets nothing.
TEST(LabelRaster, AFilopodiumReachingOutByLessThanAVoxelKeepsItsTipsVoxel) {
  VoxelGridGeometry paper = grid(Vec3::Zero(), 0.126, Vec3i(40, 40, 8));
  paper.voxel_size_um.z() = 1.0;
  for (const double tip_z : {5.7, 5.5}) {
    Geometry g;
    g.cells.push_back(
        cell_with_surface(1, test::box_mesh(Vec3(1, 1, 1), Vec3(4, 4, 5.6), Vec3i(3, 3, 4))));
    const Vec3 tip(2.8, 2.5, tip_z);
    g.filopodia.push_back(
        test::make_filopodium(1, 1, 0, test::straight_nodes(Vec3(2.5, 2.5, 4.2), tip, 4), 0.1));
    const LabelMasks m = rasterize_labels(g, rest_frame(g), paper);
    long voxels = 0;
    for (auto l : m.filopodia.values()) voxels += l == 1;
    const auto tip_voxel = static_cast<std::size_t>(paper.voxel_of(tip.x(), tip.y(), tip.z()));
    if (tip_z > 5.6) {
      EXPECT_EQ(voxels, 1);
      EXPECT_EQ(m.filopodia[tip_voxel], 1);
    } else {
      EXPECT_EQ(voxels, 0);  // inside its body: all of it is body
    }
    EXPECT_EQ(m.cells[tip_voxel], 1);
  }
}

}  // namespace
}  // namespace filosim

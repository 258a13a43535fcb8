// Boundary extraction and the manifold checks on hand-made meshes.
#include <gtest/gtest.h>

#include "geometry/surface_extraction.h"
#include "geometry/surface_normals.h"
#include "mesh_checks.h"
#include "small_meshes.h"

namespace filosim {
namespace {

TetMesh two_tets(const Mat3X& x, const Eigen::Vector4i& a, const Eigen::Vector4i& b) {
  TetMesh m;
  m.rest_positions = x;
  m.tets.resize(4, 2);
  m.tets.col(0) = a;
  m.tets.col(1) = b;
  return m;
}

TEST(SurfaceExtraction, BlockBoundaryIsClosedOutwardAndComplete) {
  const TetMesh block = test::kuhn_block(3, 1.0);
  const Surface s = extract_surface(block);
  EXPECT_EQ(s.triangles.cols(), 6 * 9 * 2);             // 6 faces of 3×3 squares, 2 triangles each
  EXPECT_EQ(static_cast<int>(s.nodes.size()), 64 - 8);  // all but the 2×2×2 interior nodes
  EXPECT_TRUE(std::is_sorted(s.nodes.begin(), s.nodes.end()));
  EXPECT_TRUE(test::surface_is_closed_and_outward(block, s));
  EXPECT_EQ(boundary_defect(block, s), "");
  // Outward: each triangle's normal is the face's axis direction pointing away from the block.
  for (Eigen::Index t = 0; t < s.triangles.cols(); ++t) {
    const Vec3 n = triangle_normal(block.rest_positions, s, t);
    const Vec3 c =
        (block.rest_positions.col(s.triangles(0, t)) + block.rest_positions.col(s.triangles(1, t)) +
         block.rest_positions.col(s.triangles(2, t))) /
            3 -
        Vec3::Constant(1.5);
    EXPECT_NEAR(n.dot(c), c.cwiseAbs().maxCoeff(), 1e-12);
  }
  const auto index = surface_index_of_nodes(s, block.node_count());
  EXPECT_EQ(index[static_cast<std::size_t>(s.nodes[3])], 3);
  EXPECT_EQ(index[21], -1);  // node (1, 1, 1) is interior
  // Vertex normals of a corner point along the diagonal.
  const Mat3X vn = vertex_normals(block.rest_positions, s);
  EXPECT_GT(vn.col(0).dot(-Vec3::Ones().normalized()), 0.8);
  EXPECT_EQ(vn.col(21).norm(), 0.0);
}

TEST(SurfaceExtraction, TetsTouchingAtAVertexAreNotManifold) {
  Mat3X x(3, 7);
  x << 0, 1, 0, 0, -1, 0, 0,  //
      0, 0, 1, 0, 0, -1, 0,   //
      0, 0, 0, 1, 0, 0, -1;
  const TetMesh m = two_tets(x, {0, 1, 2, 3}, {0, 5, 4, 6});
  const std::string d = boundary_defect(m, extract_surface(m));
  EXPECT_NE(d.find("touch at node 0"), std::string::npos) << d;
}

TEST(SurfaceExtraction, TetsSharingOnlyAnEdgeAreNotManifold) {
  Mat3X x(3, 6);
  x << 0, 1, 0, 0, -1, 0,  //
      0, 0, 1, 0, 0, -1,   //
      0, 0, 0, 1, 0, 0;
  // Edge (0, 3) is shared; the second tet is the first rotated by 180° about z.
  TetMesh m = two_tets(x, {0, 1, 2, 3}, {0, 4, 5, 3});
  const std::string d = boundary_defect(m, extract_surface(m));
  EXPECT_NE(d.find("boundary edge"), std::string::npos) << d;
}

TEST(SurfaceExtraction, OverlappingTetsAreDetected) {
  Mat3X x(3, 5);
  x << 0, 1, 0, 0, 0.2,  //
      0, 0, 1, 0, 0.2,   //
      0, 0, 0, 1, 0.2;
  // Both tets lie above face (0, 1, 2): they overlap.
  const TetMesh m = two_tets(x, {0, 1, 2, 3}, {0, 1, 2, 4});
  const std::string d = boundary_defect(m, extract_surface(m));
  EXPECT_NE(d.find("overlap"), std::string::npos) << d;
}

}  // namespace
}  // namespace filosim

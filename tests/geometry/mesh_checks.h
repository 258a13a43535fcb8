#pragma once
// Independent checks of a body mesh shared by the geometry tests.
#include <gtest/gtest.h>

#include <cstring>

#include "geometry/cell_geometry.h"
#include "geometry/tet_mesh.h"

namespace filosim::test {

/// Every tetrahedron positively oriented, every boundary triangle a face of its triangle_tet,
/// the surface closed (each edge in exactly two triangles, opposite directions) and outward:
/// the divergence theorem over the surface, ∮ x·n dA / 3, gives the tetrahedra's volume.
::testing::AssertionResult surface_is_closed_and_outward(const TetMesh& mesh, const Surface& s);

/// The smallest interior angle of the boundary triangles [degrees].
double min_surface_angle_deg(const TetMesh& mesh, const Surface& s);

/// Bitwise equality of positions and indices.
inline bool identical_bytes(const TetMesh& a, const TetMesh& b) {
  return a.rest_positions.cols() == b.rest_positions.cols() && a.tets.cols() == b.tets.cols() &&
         std::memcmp(a.rest_positions.data(), b.rest_positions.data(),
                     sizeof(double) * static_cast<std::size_t>(a.rest_positions.size())) == 0 &&
         std::memcmp(a.tets.data(), b.tets.data(),
                     sizeof(int) * static_cast<std::size_t>(a.tets.size())) == 0;
}

}  // namespace filosim::test

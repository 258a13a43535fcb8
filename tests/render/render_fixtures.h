#pragma once
// Rest geometry built by hand for the texture tests (the geometry module's generators are
// written concurrently): box and ellipsoid tet meshes, filopodia along given centrelines, and
// frames moved rigidly.
#include <vector>

#include "common/types.h"
#include "geometry/cell_geometry.h"
#include "geometry/frame.h"

namespace filosim::test {

/// The box [lo, hi] split into cells.x × cells.y × cells.z cubes of 6 tetrahedra each (Kuhn),
/// positively oriented.
TetMesh box_mesh(const Vec3& lo, const Vec3& hi, const Vec3i& cells);

/// An ellipsoid: the box [−1, 1]³ of n³ cubes mapped radially onto the unit ball
/// (u ↦ u ‖u‖∞ / ‖u‖₂), scaled by the semi-axes and moved to `centre`. Nodes on the boundary
/// lie on the ellipsoid. Throws std::logic_error if a tetrahedron comes out inverted.
TetMesh ellipsoid_mesh(const Vec3& centre, const Vec3& semi_axes_um, int n);

/// A cell with rest volume and centroid filled in (no surface: the texture does not use it).
CellGeometry make_cell(int label, TetMesh mesh);

/// A filopodium through the given centreline nodes (3×(k+1)) with twist-free (parallel
/// transported) rest frames whose local x is the tangent: one-sided at the ends, the mean of
/// the two chords at interior nodes.
FilopodiumGeometry make_filopodium(int label, int cell, int index_in_cell, const Mat3X& nodes,
                                   double radius_um);

/// Nodes evenly along the segment from a to b, `elements` elements.
Mat3X straight_nodes(const Vec3& a, const Vec3& b, int elements);

/// The frame of `g` at rest, moved by x ↦ rotation · x + translation (rotations of the
/// filopodium frames composed with it).
Frame rigidly_moved_frame(const Geometry& g, const Mat3& rotation, const Vec3& translation);

}  // namespace filosim::test

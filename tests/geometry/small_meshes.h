#pragma once
// Small hand-made tetrahedral meshes for the geometry tests.
#include <initializer_list>

#include "geometry/tet_mesh.h"

namespace filosim::test {

/// The cube [0, s]³ + origin as 6 tetrahedra around its diagonal (Kuhn's triangulation),
/// positively oriented; node i is the corner (i & 1, i >> 1 & 1, i >> 2 & 1) · s + origin.
TetMesh kuhn_cube(double s = 1.0, const Vec3& origin = Vec3::Zero());

/// n × n × n Kuhn cubes of side h filling [0, n h]³ + origin (shared nodes merged).
TetMesh kuhn_block(int n, double h, const Vec3& origin = Vec3::Zero());

/// A filopodium's node positions (3 × n) from a list of points.
Mat3X chain(std::initializer_list<Vec3> points);

}  // namespace filosim::test

#pragma once
// Test geometry: closed triangulated ellipsoids (subdivided icosahedra, outward CCW) standing in
// for tet-body surfaces, and polyline chains.
#include "common/random.h"
#include "common/types.h"
#include "geometry/surface.h"

namespace filosim::test {

struct TestBody {
  Surface surface;
  Mat3X positions;  ///< 3×n, every node on the surface
};

/// A subdivided icosahedron (20 · 4^subdivisions triangles) on the ellipsoid with these semi-axes,
/// rotated by `rotation` and centred at `centre`.
TestBody ellipsoid_body(int subdivisions, const Vec3& radii, const Vec3& centre,
                        const Mat3& rotation = Mat3::Identity());

/// A uniformly random rotation.
Mat3 random_rotation(RandomStream& r);

/// Highest projection of the body's nodes on the unit direction u.
double support(const Mat3X& positions, const Vec3& u);

/// 3×(k+1) nodes of a straight chain from `start` along unit `direction`.
Mat3X straight_chain(const Vec3& start, const Vec3& direction, int segments, double segment_um);

}  // namespace filosim::test

#pragma once
// The rest centreline of a filopodium: a curve of constant curvature and torsion (a circular
// arc when the torsion is 0, a helix otherwise), and twist-free frames along it.
#include <vector>

#include "common/types.h"

namespace filosim {

struct CenterlineShape {
  double length_um = 1.0;           ///< arc length L, > 0
  double bend_rad = 0.0;            ///< total turning ∫κ ds = κ L, >= 0
  double torsion_per_um = 0;        ///< τ; 0 gives a planar arc
  double segment_length_um = 0.25;  ///< target element length, > 0
};

struct Centerline {
  Mat3X positions;  ///< 3×(k+1) nodes at equal arc-length spacing L/k, k = max(1, round(L/ds))
  Mat3X tangents;   ///< 3×(k+1) unit tangents of the exact curve at the nodes
};

/// The curve starting at `root` with unit tangent `t0`, curving initially towards the unit
/// `n0` ⊥ t0 (the principal normal; irrelevant when bend is 0), with constant curvature
/// κ = bend/L and torsion τ: the tangent rotates about the fixed axis a = (τ t0 + κ b0)/ω at
/// rate ω = √(κ² + τ²), b0 = t0 × n0.
Centerline constant_curvature_centerline(const Vec3& root, const Vec3& t0, const Vec3& n0,
                                         const CenterlineShape& shape);

/// Frames along the tangents with local x = tangent and no twist: frame i+1 is frame i turned
/// by the smallest rotation taking tangent i to tangent i+1 (discrete parallel transport,
/// Bishop's frame). Frame 0 has y axis `y0` (a unit vector ⊥ tangent 0).
std::vector<Quat> parallel_transport_frames(const Mat3X& tangents, const Vec3& y0);

/// A unit vector ⊥ the unit `t`, from the world axis least aligned with it.
Vec3 any_perpendicular(const Vec3& t);

}  // namespace filosim

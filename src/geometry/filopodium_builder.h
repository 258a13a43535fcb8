#pragma once
// One filopodium's rest geometry from its drawn attributes and a placement on its body.
#include "common/random.h"
#include "geometry/cell_geometry.h"
#include "geometry/centerline.h"
#include "geometry/surface_sampling.h"
#include "scene/scene.h"

namespace filosim {

/// What is drawn once per filopodium (not redrawn when its placement is resampled).
struct FilopodiumAttributes {
  CenterlineShape shape;
  double radius_um = 0.0;
  double tip_force_pn = 0.0;
};

/// Length, radius and bend uniform in their ranges; torsion τ = κ·u with u uniform in [−1, 1]
/// (κ = bend/length), so the centreline is anything from a planar arc to a helix whose pitch
/// angle is 45°; the tip-force amplitude uniform in its range (0 without tip force).
FilopodiumAttributes draw_attributes(const Range& length_um, const Range& radius_um,
                                     const Range& bend_rad, double segment_length_um,
                                     const TipForceSpec& tip_force, RandomStream random);

/// Where and which way a filopodium starts.
struct Placement {
  SurfacePoint root;                ///< on the body's surface
  Vec3 tangent = Vec3::Zero();      ///< unit initial direction
  Vec3 bend_normal = Vec3::Zero();  ///< unit, ⊥ tangent: where the centreline first curves
};

/// A unit vector uniformly distributed on the spherical cap of half-angle `half_angle` about
/// the unit `axis`.
Vec3 sample_cap(const Vec3& axis, double half_angle, RandomStream& random);
/// A unit vector ⊥ the unit `t` at a uniformly random azimuth.
Vec3 sample_perpendicular(const Vec3& t, RandomStream& random);

/// The embedding of a surface point in the tetrahedron its triangle is a face of: the
/// triangle's barycentric weights on its three nodes, 0 on the fourth.
TetEmbedding surface_embedding(const CellGeometry& body, const SurfacePoint& p);

/// The rest geometry (positions, frames, root embedding, radius, tip force) for a placement;
/// node 0 is exactly the embedding's rest position. Label, cell, material, root kind and tip
/// force spec are the caller's to fill.
FilopodiumGeometry build_filopodium(const CellGeometry& body, const FilopodiumAttributes& a,
                                    const Placement& placement);

}  // namespace filosim

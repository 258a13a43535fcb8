#pragma once
// The implicit description of a generated cell body (docs/scene-format.md, body.shape "sphere" or
// "ellipsoid"): a solid that is star-shaped about its centre, whose radius along each direction
// is the (rotated) ellipsoid's plus a smooth radial perturbation of seeded gradient noise.
#include "common/gradient_noise.h"
#include "common/random.h"
#include "common/types.h"
#include "scene/scene.h"

namespace filosim {

/// The rotation of body.orientation = [a, b, c]: by a about world x, then by b about world y,
/// then by c about world z, i.e. R = Rz(c) Ry(b) Rx(a). Column i is semi-axis i's direction.
Mat3 body_rotation(const Vec3& orientation_rad);

class RadialBody {
 public:
  /// `spec`: shape sphere or ellipsoid, radii > 0, 0 <= roughness amplitude < the smallest
  /// semi-axis (so the radius stays positive), roughness scale > 0. The noise's lattice is
  /// drawn from `roughness_stream`.
  RadialBody(const BodySpec& spec, RandomStream roughness_stream);

  const Vec3& center() const { return center_; }

  /// The surface's distance from the centre along the unit world direction `u` [µm], > 0:
  /// r(u) = e(u) + A·n(e(u) u_b / s), with e the ellipsoid's radius, u_b = Rᵀu the direction
  /// in the body's frame, n in [−1, 1] the gradient noise (lattice spacing 1), A the roughness
  /// amplitude and s its feature size. The noise is sampled on the unperturbed surface in the
  /// body frame, so the bumps are about s apart whatever the cell's size, and the shape does not
  /// depend on where the cell is placed.
  double radius(const Vec3& u) const;

  /// |p − c| − r(direction of p − c): < 0 inside, 0 on the surface, > 0 outside [µm].
  double level(const Vec3& p) const;

  /// A ball about center() of this radius contains the body.
  double bounding_radius() const { return radii_.maxCoeff() + amplitude_; }
  /// The ball about center() of this radius lies inside the body.
  double inner_radius() const { return radii_.minCoeff() - amplitude_; }

 private:
  Vec3 center_;
  Vec3 radii_;
  Mat3 rotation_;
  double amplitude_;
  double scale_;
  GradientNoise noise_;
};

}  // namespace filosim

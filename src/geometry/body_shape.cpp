#include "geometry/body_shape.h"

#include <cassert>
#include <cmath>

namespace filosim {

Mat3 body_rotation(const Vec3& orientation_rad) {
  const Eigen::AngleAxisd rx(orientation_rad.x(), Vec3::UnitX());
  const Eigen::AngleAxisd ry(orientation_rad.y(), Vec3::UnitY());
  const Eigen::AngleAxisd rz(orientation_rad.z(), Vec3::UnitZ());
  return (rz * ry * rx).toRotationMatrix();
}

RadialBody::RadialBody(const BodySpec& spec, RandomStream roughness_stream)
    : center_(spec.center_um),
      radii_(spec.radii_um),
      rotation_(body_rotation(spec.orientation_rad)),
      amplitude_(spec.roughness_amplitude_um),
      scale_(spec.roughness_scale_um),
      noise_(roughness_stream) {
  assert(spec.shape != BodyShape::mesh);
  assert(radii_.minCoeff() > 0.0 && amplitude_ >= 0.0 && amplitude_ < radii_.minCoeff());
  assert(scale_ > 0.0);
}

double RadialBody::radius(const Vec3& u) const {
  const Vec3 ub = rotation_.transpose() * u;
  const double e = 1.0 / ub.cwiseQuotient(radii_).norm();
  if (amplitude_ == 0.0) return e;
  return e + amplitude_ * noise_.value(ub * (e / scale_));
}

double RadialBody::level(const Vec3& p) const {
  const Vec3 d = p - center_;
  const double r = d.norm();
  // At the centre every direction is as good: the level is −(distance to the surface) there.
  if (r == 0.0) return -radius(Vec3::UnitX());
  return r - radius(d / r);
}

}  // namespace filosim

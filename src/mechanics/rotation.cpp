#include "mechanics/rotation.h"

namespace filosim {

Quat rotate_spatially(const Quat& q, const Vec3& delta_theta) {
  return (rotation_exp<double>(delta_theta) * q).normalized();
}

Vec3 rotation_difference(const Quat& a, const Quat& b) {
  return rotation_log<double>(a * b.conjugate());
}

}  // namespace filosim

#pragma once
// Bullet in double precision, and conversions between its vectors and ours.
#include <LinearMath/btVector3.h>

#include "common/types.h"

// bullet-float64 defines BT_USE_DOUBLE_PRECISION; without it btScalar is float and GJK's
// absolute tolerances are wrong below ~1 mm features (docs/architecture.md, "Collision").
static_assert(sizeof(btScalar) == 8, "filosim links Bullet in double precision (bullet-float64)");

namespace filosim {

inline btVector3 to_bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Vec3 from_bt(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

}  // namespace filosim

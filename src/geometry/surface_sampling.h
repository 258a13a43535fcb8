#pragma once
// Points on a body's boundary surface: uniform by area (the candidates of Poisson-disk root
// sampling) and where a ray from inside leaves the body (explicit filopodia).
#include <optional>
#include <vector>

#include "common/random.h"
#include "common/types.h"
#include "geometry/surface.h"

namespace filosim {

struct SurfacePoint {
  Eigen::Index triangle = -1;
  Vec3 barycentric = Vec3::Zero();  ///< weights of the triangle's three nodes
  Vec3 position = Vec3::Zero();
};

class AreaSampler {
 public:
  /// The surface of a mesh with node positions `positions`; keeps references to both.
  AreaSampler(const Mat3X& positions, const Surface& surface);

  /// A point uniformly distributed over the surface's area (two numbers of `random` for the
  /// triangle and two for the point in it).
  SurfacePoint sample(RandomStream& random) const;
  double area() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }

 private:
  const Mat3X& positions_;
  const Surface& surface_;
  std::vector<double> cumulative_;  // running sum of triangle areas
};

/// The last point where the ray origin + s·direction (s > 0) crosses the surface: where it
/// leaves the body for good. Nothing if it never crosses.
std::optional<SurfacePoint> ray_exit(const Mat3X& positions, const Surface& surface,
                                     const Vec3& origin, const Vec3& direction);

/// The point of triangle t at barycentric coordinates b.
Vec3 surface_position(const Mat3X& positions, const Surface& surface, Eigen::Index t,
                      const Vec3& b);

}  // namespace filosim

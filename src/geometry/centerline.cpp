#include "geometry/centerline.h"

#include <algorithm>
#include <cmath>

namespace filosim {
namespace {

// sin(x)/x, accurate near 0.
double sinc(double x) { return std::abs(x) < 1e-4 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }

}  // namespace

Centerline constant_curvature_centerline(const Vec3& root, const Vec3& t0, const Vec3& n0,
                                         const CenterlineShape& shape) {
  const double length = shape.length_um;
  const int k = std::max(1, static_cast<int>(std::lround(length / shape.segment_length_um)));
  const double kappa = shape.bend_rad / length;
  const double tau = shape.torsion_per_um;
  const double omega = std::hypot(kappa, tau);
  const Vec3 b0 = t0.cross(n0);
  const Vec3 axis = omega > 0 ? Vec3((tau * t0 + kappa * b0) / omega) : t0;
  // t0 = (t0·a) a + t⊥; the tangent's component along a is constant, t⊥ turns about a.
  const double along = t0.dot(axis);
  const Vec3 perp = t0 - along * axis;
  const Vec3 perp2 = axis.cross(perp);
  Centerline c;
  c.positions.resize(3, k + 1);
  c.tangents.resize(3, k + 1);
  for (int i = 0; i <= k; ++i) {
    const double s = length * i / k;
    const double phi = omega * s;
    // ∫0^s cos(ωσ) dσ = s sinc(φ), ∫0^s sin(ωσ) dσ = (1 − cos φ)/ω = ω s²/2 · sinc²(φ/2).
    const double c_int = s * sinc(phi);
    const double s_int = 0.5 * omega * s * s * sinc(0.5 * phi) * sinc(0.5 * phi);
    c.positions.col(i) = root + along * s * axis + c_int * perp + s_int * perp2;
    c.tangents.col(i) = (along * axis + std::cos(phi) * perp + std::sin(phi) * perp2).normalized();
  }
  return c;
}

std::vector<Quat> parallel_transport_frames(const Mat3X& tangents, const Vec3& y0) {
  std::vector<Quat> frames;
  frames.reserve(static_cast<std::size_t>(tangents.cols()));
  Mat3 r;
  r.col(0) = tangents.col(0).normalized();
  r.col(1) = (y0 - y0.dot(r.col(0)) * r.col(0)).normalized();
  r.col(2) = r.col(0).cross(r.col(1));
  frames.emplace_back(r);
  for (Eigen::Index i = 1; i < tangents.cols(); ++i) {
    const Quat turn = Quat::FromTwoVectors(tangents.col(i - 1), tangents.col(i));
    frames.push_back((turn * frames.back()).normalized());
  }
  return frames;
}

Vec3 any_perpendicular(const Vec3& t) {
  Eigen::Index axis = 0;
  t.cwiseAbs().minCoeff(&axis);
  const Vec3 e = Vec3::Unit(axis);
  return (e - e.dot(t) * t).normalized();
}

}  // namespace filosim

#pragma once
// Rotation utilities on SO(3): skew matrices, the exponential and logarithm maps of unit
// quaternions, and the left Jacobian of SO(3) with its inverse.
//
// Conventions used throughout mechanics/: a rotation vector θ (axis × angle, rad) maps to the
// rotation exp(θ); spatial (world-axis) perturbations act on the left, q → exp(δθ) q, which is
// how a beam node's angular velocity (world axes) advances its rotation. The left Jacobian J_l
// relates the two: exp(θ + dθ) = exp(J_l(θ) dθ) exp(θ) to first order, so
// log(exp(ε) exp(θ)) = θ + J_l⁻¹(θ) ε + O(ε²) (Chirikjian 2011, vol. 2, Sect. 10.6; Barfoot 2017,
// Sect. 7.1.5).
//
// Every function is a template on the scalar so that the beam element can differentiate
// through it (automatic differentiation of the consistent tangent). Near angle 0 the
// trigonometric ratios are evaluated from their Taylor series in θ² (never through √(θ·θ)),
// so every function is smooth there, derivatives included.
#include <cmath>

#include "common/types.h"

namespace filosim {

template <class S>
using Vec3T = Eigen::Matrix<S, 3, 1>;
template <class S>
using Mat3T = Eigen::Matrix<S, 3, 3>;
template <class S>
using QuatT = Eigen::Quaternion<S>;

/// [v]×, the matrix of v × ·.
template <class S>
Mat3T<S> skew(const Vec3T<S>& v) {
  Mat3T<S> m;
  m << S(0), -v.z(), v.y(), v.z(), S(0), -v.x(), -v.y(), v.x(), S(0);
  return m;
}

/// The axial vector of a 3×3 matrix: vee(m) with vee([v]×) = v (antisymmetric part only).
template <class S>
Vec3T<S> vee(const Mat3T<S>& m) {
  return Vec3T<S>(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1)) / S(2);
}

namespace detail {
// Below this θ² (rad²) the ratios are Taylor series; the first dropped term is < 1e-18.
inline constexpr double small_angle_squared = 1e-2;

/// Σ_k c[k] x^k by Horner's rule.
template <class S, std::size_t N>
S polynomial(const S& x, const double (&c)[N]) {
  S r = S(c[N - 1]);
  for (std::size_t k = N - 1; k-- > 0;) r = r * x + S(c[k]);
  return r;
}
}  // namespace detail

/// exp(θ) as a unit quaternion; θ is a rotation vector [rad], any length.
template <class S>
QuatT<S> rotation_exp(const Vec3T<S>& theta) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S t2 = theta.squaredNorm();
  S c, s_over_t;  // cos(θ/2), sin(θ/2)/θ
  if (t2 < S(detail::small_angle_squared)) {
    c = detail::polynomial(t2, {1.0, -1.0 / 8, 1.0 / 384, -1.0 / 46080, 1.0 / 10321920});
    s_over_t = detail::polynomial(t2, {0.5, -1.0 / 48, 1.0 / 3840, -1.0 / 645120, 1.0 / 185794560});
  } else {
    const S t = sqrt(t2);
    c = cos(t / S(2));
    s_over_t = sin(t / S(2)) / t;
  }
  const Vec3T<S> v = s_over_t * theta;
  return QuatT<S>(c, v.x(), v.y(), v.z());
}

/// log(q): the rotation vector of a unit quaternion, with angle in [0, π] (q and −q give the
/// same result). Singular only at angle π, where the axis sign is ambiguous.
template <class S>
Vec3T<S> rotation_log(const QuatT<S>& q) {
  using std::atan2;
  using std::sqrt;
  S w = q.w();
  Vec3T<S> v = q.vec();
  if (w < S(0)) {
    w = -w;
    v = -v;
  }
  const S s2 = v.squaredNorm();
  // The angle is 2 atan2(|v|, w); its ratio to |v| is even in |v|, so for small tan²(θ/2) it is
  // the series (2/w) Σ (−t)^k / (2k+1) in t = |v|²/w².
  if (s2 < S(detail::small_angle_squared) * w * w) {
    const S t = s2 / (w * w);
    const S f = detail::polynomial(
        t, {1.0, -1.0 / 3, 1.0 / 5, -1.0 / 7, 1.0 / 9, -1.0 / 11, 1.0 / 13, -1.0 / 15});
    return (S(2) * f / w) * v;
  }
  const S s = sqrt(s2);
  return (S(2) * atan2(s, w) / s) * v;
}

/// J_l(θ) = I + (1 − cos θ)/θ² [θ]× + (θ − sin θ)/θ³ [θ]×².
template <class S>
Mat3T<S> left_jacobian(const Vec3T<S>& theta) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S t2 = theta.squaredNorm();
  S a, b;
  if (t2 < S(detail::small_angle_squared)) {
    a = detail::polynomial(t2, {0.5, -1.0 / 24, 1.0 / 720, -1.0 / 40320, 1.0 / 3628800});
    b = detail::polynomial(t2, {1.0 / 6, -1.0 / 120, 1.0 / 5040, -1.0 / 362880, 1.0 / 39916800});
  } else {
    const S t = sqrt(t2);
    a = (S(1) - cos(t)) / t2;
    b = (t - sin(t)) / (t2 * t);
  }
  const Mat3T<S> k = skew(theta);
  return Mat3T<S>::Identity() + a * k + b * (k * k);
}

/// J_l⁻¹(θ) = I − ½[θ]× + (1/θ² − (1 + cos θ)/(2θ sin θ)) [θ]×², for angles below π.
template <class S>
Mat3T<S> left_jacobian_inverse(const Vec3T<S>& theta) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S t2 = theta.squaredNorm();
  S beta;
  if (t2 < S(detail::small_angle_squared)) {
    beta =
        detail::polynomial(t2, {1.0 / 12, 1.0 / 720, 1.0 / 30240, 1.0 / 1209600, 1.0 / 47900160});
  } else {
    const S t = sqrt(t2);
    beta = S(1) / t2 - (S(1) + cos(t)) / (S(2) * t * sin(t));
  }
  const Mat3T<S> k = skew(theta);
  return Mat3T<S>::Identity() - S(0.5) * k + beta * (k * k);
}

/// q → exp(δθ) q, renormalised against drift: the update of a node's rotation by a spatial
/// rotation vector δθ [rad] (e.g. h ω with ω the angular velocity in world axes).
Quat rotate_spatially(const Quat& q, const Vec3& delta_theta);

/// The rotation vector taking b to a in world axes: log(a b⁻¹), angle in [0, π].
Vec3 rotation_difference(const Quat& a, const Quat& b);

}  // namespace filosim

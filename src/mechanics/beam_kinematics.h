#pragma once
// Corotational kinematics of one beam element, generic in the scalar (used with double, and
// with automatic-differentiation scalars for the consistent tangent in beam_element.cpp).
//
// The element frame E follows Crisfield (1990) and Battini & Pacoste (2002, Sect. 3): its x
// axis e₁ is the chord, and its transverse axes are those of the mean nodal triad R̄ turned by
// the smallest rotation P that takes R̄'s x axis r₁ onto e₁ (E = P R̄, the quaternion form of
// Crisfield's e₂ = r₂ − (e₁·r₂)/(1 + e₁·r₁) (e₁ + r₁)). R̄ is the geodesic midpoint of the two
// nodal triads, the normalised sum of their quaternions. The triad of node i is its rotation
// times a constant offset, t_i = q_i ⊗ o_i, chosen so that t_a = t_b = E at rest; a curved
// rest centreline therefore carries no stress.
//
// Deformation d = (ū, θ̄_a, θ̄_b): chord elongation ū = l − L and the nodal triads relative to the
// frame, θ̄_i = log(Eᵀ t_i) (element axes). Its Jacobian B = ∂d/∂δ with respect to the 12
// perturbations δ = (δx_a, δθ_a, δx_b, δθ_b), positions x → x + δx and spatial rotations
// q → exp(δθ) q, is, with Δ = δx_b − δx_a and c = 1 + r₁·e₁:
//   dū    = e₁·Δ
//   dθ̄_i  = J_l⁻¹(θ̄_i) Eᵀ (δθ_i − ω_E)
//   ω_E   = e₁ ω₁ + e₁ × Δ / l                   (spin of the frame)
//   ω₁    = ((r₁ + e₁)·ω̄ + (e₁ × r₁)·Δ / l) / c     (its twist about the chord)
//   ω̄     = Σ_i (w_i I − [v_i]×) δθ_i / |t_a + t_b|  (spin of the mean, (w_i, v_i) = t_i ⊗ R̄⁻¹)
// ω₁ comes from differentiating P (e₁·ω_P = −(dr₁ + de₁)·(r₁ × e₁)/c) and E = P R̄.
#include <cmath>

#include "mechanics/rotation.h"

namespace filosim {

template <class S>
struct BeamKinematicsT {
  Eigen::Matrix<S, 7, 1> deformation;  ///< d = (ū [µm], θ̄_a [rad], θ̄_b [rad])
  Eigen::Matrix<S, 7, 12> jacobian;    ///< B = ∂d/∂δ, δ = (δx_a, δθ_a, δx_b, δθ_b)
};

/// The mean of two nodal triads (quaternions taken in the same hemisphere); also returns
/// |t_a ± t_b|, the normalisation that enters the mean's spin.
template <class S>
QuatT<S> triad_mean(const QuatT<S>& ta, QuatT<S>& tb, S& sum_norm) {
  if (ta.coeffs().dot(tb.coeffs()) < S(0)) tb.coeffs() = -tb.coeffs();
  const Eigen::Matrix<S, 4, 1> sum = ta.coeffs() + tb.coeffs();
  sum_norm = sum.norm();  // >= √2: the two lie in one hemisphere
  QuatT<S> mean;
  mean.coeffs() = sum / sum_norm;
  return mean;
}

/// E = P R̄ with P the smallest rotation taking R̄'s x axis onto the chord direction e1.
/// Requires 1 + r₁·e₁ > 0 (the chord not turned by 180° from the mean triad).
template <class S>
QuatT<S> corotational_frame(const Vec3T<S>& e1, const QuatT<S>& mean) {
  using std::sqrt;
  const Vec3T<S> r1 = mean.toRotationMatrix().col(0);
  const S c = S(1) + r1.dot(e1);
  const Vec3T<S> w = r1.cross(e1) / sqrt(S(2) * c);
  const QuatT<S> p(c / sqrt(S(2) * c), w.x(), w.y(), w.z());
  return p * mean;
}

/// d and B of an element with rest length L [µm] and triad offsets o_a, o_b, at node positions
/// xa, xb [µm] and node rotations qa, qb (unit quaternions, node axes → world).
template <class S>
BeamKinematicsT<S> beam_kinematics_generic(double rest_length_um, const Quat& offset_a,
                                           const Quat& offset_b, const Vec3T<S>& xa,
                                           const QuatT<S>& qa, const Vec3T<S>& xb,
                                           const QuatT<S>& qb) {
  const Mat3T<S> I = Mat3T<S>::Identity();
  const Vec3T<S> chord = xb - xa;
  const S l = chord.norm();
  const Vec3T<S> e1 = chord / l;

  const QuatT<S> ta = qa * offset_a.template cast<S>();
  QuatT<S> tb = qb * offset_b.template cast<S>();
  S sum_norm;
  const QuatT<S> mean = triad_mean(ta, tb, sum_norm);
  const QuatT<S> frame = corotational_frame(e1, mean);
  const Mat3T<S> Et = frame.toRotationMatrix().transpose();
  const Vec3T<S> r1 = mean.toRotationMatrix().col(0);
  const S c = S(1) + r1.dot(e1);

  BeamKinematicsT<S> k;
  const Vec3T<S> theta_a = rotation_log(QuatT<S>(frame.conjugate() * ta));
  const Vec3T<S> theta_b = rotation_log(QuatT<S>(frame.conjugate() * tb));
  k.deformation(0) = l - S(rest_length_um);
  k.deformation.template segment<3>(1) = theta_a;
  k.deformation.template segment<3>(4) = theta_b;

  // Spin of the mean triad per unit δθ_a, δθ_b.
  const QuatT<S> pa = ta * mean.conjugate();
  const QuatT<S> pb = tb * mean.conjugate();
  const Mat3T<S> Ma = (pa.w() * I - skew<S>(pa.vec())) / sum_norm;
  const Mat3T<S> Mb = (pb.w() * I - skew<S>(pb.vec())) / sum_norm;

  // G: ω_E = G δ.
  const Vec3T<S> twist_chord = e1.cross(r1) / (l * c);
  const Vec3T<S> twist_mean = (r1 + e1) / c;
  Eigen::Matrix<S, 1, 12> g1;
  g1 << -twist_chord.transpose(), twist_mean.transpose() * Ma, twist_chord.transpose(),
      twist_mean.transpose() * Mb;
  Eigen::Matrix<S, 3, 12> G = e1 * g1;
  const Mat3T<S> chord_spin = skew<S>(e1) / l;
  G.template block<3, 3>(0, 0) -= chord_spin;
  G.template block<3, 3>(0, 6) += chord_spin;

  k.jacobian.setZero();
  k.jacobian.template block<1, 3>(0, 0) = -e1.transpose();
  k.jacobian.template block<1, 3>(0, 6) = e1.transpose();
  Eigen::Matrix<S, 3, 12> relative = -G;
  relative.template block<3, 3>(0, 3) += I;
  k.jacobian.template block<3, 12>(1, 0) = left_jacobian_inverse(theta_a) * Et * relative;
  relative = -G;
  relative.template block<3, 3>(0, 9) += I;
  k.jacobian.template block<3, 12>(4, 0) = left_jacobian_inverse(theta_b) * Et * relative;
  return k;
}

}  // namespace filosim

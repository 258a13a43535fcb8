#include "mechanics/tet_element.h"

#include <Eigen/LU>
#include <cmath>
#include <sstream>

#include "common/error.h"

namespace filosim {

namespace {

Mat3 shape_matrix(const Mat34& x) {
  Mat3 d;
  d << x.col(1) - x.col(0), x.col(2) - x.col(0), x.col(3) - x.col(0);
  return d;
}

// First Piola–Kirchhoff stress P = ∂ψ/∂F = R σ(S − I).
Mat3 piola_stress(const LameParameters& lame, const PolarRotation& polar) {
  return polar.rotation * tet_corotated_stress(lame, polar);
}

// Nodal forces of a stress P: f_a = −V P ∇N_a.
Mat34 nodal_forces(const TetRestData& rest, const Mat3& piola) {
  return -rest.volume_um3 * piola * rest.shape_gradients;
}

}  // namespace

TetRestData tet_rest_data(const Mat34& rest_positions) {
  TetRestData rest;
  rest.rest_positions = rest_positions;
  const Mat3 dm = shape_matrix(rest_positions);
  rest.volume_um3 = dm.determinant() / 6.0;
  if (!(rest.volume_um3 > 0.0)) {
    std::ostringstream msg;
    msg << "tetrahedron with non-positive rest volume " << rest.volume_um3 << " um^3";
    throw NumericalError(msg.str());
  }
  rest.inverse_rest_shape = dm.inverse();
  // ∇N_a for a = 1..3 are the rows of D_m⁻¹; ∇N_0 = −Σ of them.
  rest.shape_gradients.rightCols<3>() = rest.inverse_rest_shape.transpose();
  rest.shape_gradients.col(0) = -rest.shape_gradients.rightCols<3>().rowwise().sum();
  return rest;
}

Mat3 tet_stiffness_block(const Mat34& rotated_gradients, double volume_um3,
                         const LameParameters& lame, int a, int b) {
  // Through one outer product, so that block (b, a) is the transpose of (a, b) bit for bit.
  const Mat3 outer = rotated_gradients.col(a) * rotated_gradients.col(b).transpose();
  return volume_um3 * (lame.lambda_pa * outer + lame.mu_pa * outer.transpose() +
                       lame.mu_pa * outer.trace() * Mat3::Identity());
}

Mat34 tet_stiffness_product(const Mat34& rotated_gradients, double volume_um3,
                            const LameParameters& lame, const Mat34& v) {
  const Mat3 h = v * rotated_gradients.transpose();
  Mat3 stress = lame.mu_pa * (h + h.transpose());
  stress.diagonal().array() += lame.lambda_pa * h.trace();
  return (volume_um3 * stress) * rotated_gradients;
}

namespace {

Mat12 stiffness_from_gradients(const Mat34& gradients, double volume_um3,
                               const LameParameters& lame) {
  Mat12 k;
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      k.block<3, 3>(3 * a, 3 * b) = tet_stiffness_block(gradients, volume_um3, lame, a, b);
    }
  }
  return k;
}

}  // namespace

Mat12 tet_rest_stiffness(const TetRestData& rest, const LameParameters& lame) {
  return stiffness_from_gradients(rest.shape_gradients, rest.volume_um3, lame);
}

Mat3 tet_deformation_gradient(const TetRestData& rest, const Mat34& x) {
  return shape_matrix(x) * rest.inverse_rest_shape;
}

double tet_energy(const TetRestData& rest, const LameParameters& lame, const Mat34& x) {
  return tet_energy(rest, lame, polar_rotation(tet_deformation_gradient(rest, x)));
}

double tet_energy(const TetRestData& rest, const LameParameters& lame, const PolarRotation& polar) {
  const Mat3 strain = polar.stretch - Mat3::Identity();
  const double trace = strain.trace();
  return rest.volume_um3 *
         (lame.mu_pa * strain.squaredNorm() + 0.5 * lame.lambda_pa * trace * trace);
}

Mat34 tet_force(const TetRestData& rest, const LameParameters& lame, const PolarRotation& polar) {
  return nodal_forces(rest, piola_stress(lame, polar));
}

Mat34 tet_force(const TetRestData& rest, const LameParameters& lame, const Mat34& x) {
  return tet_force(rest, lame, polar_rotation(tet_deformation_gradient(rest, x)));
}

Mat12 tet_stiffness(const TetRestData& rest, const LameParameters& lame, const Mat34& x) {
  const PolarRotation polar = polar_rotation(tet_deformation_gradient(rest, x));
  return stiffness_from_gradients(polar.rotation * rest.shape_gradients, rest.volume_um3, lame);
}

Mat12 tet_consistent_stiffness(const TetRestData& rest, const LameParameters& lame,
                               const Mat34& x) {
  const PolarRotation polar = polar_rotation(tet_deformation_gradient(rest, x));
  const Mat3& r = polar.rotation;
  const double strain_trace = polar.stretch.trace() - 3.0;
  // dP = 2μ (dF − dR) + λ tr(Rᵀ dF) R + λ tr(S − I) dR (tr(dRᵀ F) = 0: Rᵀ dR is skew, S
  // symmetric), one column per perturbed nodal coordinate.
  Mat12 k;
  for (int j = 0; j < 12; ++j) {
    Mat34 dx = Mat34::Zero();
    dx(j % 3, j / 3) = 1.0;
    const Mat3 df = tet_deformation_gradient(rest, dx);  // F is linear in x
    const Mat3 dr = polar_rotation_differential(polar, df);
    const Mat3 dp = 2.0 * lame.mu_pa * (df - dr) +
                    lame.lambda_pa * ((r.transpose() * df).trace() * r + strain_trace * dr);
    const Mat34 dforce = nodal_forces(rest, dp);
    k.col(j) = -Eigen::Map<const Vec12>(dforce.data());
  }
  return k;
}

Mat3 tet_corotated_stress(const LameParameters& lame, const PolarRotation& polar) {
  const Mat3 strain = polar.stretch - Mat3::Identity();
  return 2.0 * lame.mu_pa * strain + lame.lambda_pa * strain.trace() * Mat3::Identity();
}

double von_mises_stress(const Mat3& stress) {
  const Mat3 deviator = stress - stress.trace() / 3.0 * Mat3::Identity();
  return std::sqrt(1.5 * deviator.squaredNorm());
}

double tet_von_mises_stress(const TetRestData& rest, const LameParameters& lame, const Mat34& x) {
  const PolarRotation polar = polar_rotation(tet_deformation_gradient(rest, x));
  return von_mises_stress(tet_corotated_stress(lame, polar));
}

}  // namespace filosim

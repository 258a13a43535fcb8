#include "mechanics/tet_rotation.h"

#include <Eigen/LU>
#include <Eigen/SVD>

namespace filosim {

PolarRotation polar_rotation(const Mat3& deformation_gradient) {
  const Eigen::JacobiSVD<Mat3> svd(deformation_gradient, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 u = svd.matrixU();
  Mat3 v = svd.matrixV();
  Vec3 sigma = svd.singularValues();  // descending, >= 0
  // Irving et al. 2004: make U and V proper rotations by negating their column of the smallest
  // singular value; each negation flips that value's sign, so it ends negative iff det F < 0.
  if (u.determinant() < 0.0) {
    u.col(2) = -u.col(2);
    sigma[2] = -sigma[2];
  }
  if (v.determinant() < 0.0) {
    v.col(2) = -v.col(2);
    sigma[2] = -sigma[2];
  }
  PolarRotation p;
  p.rotation = u * v.transpose();
  p.stretch = v * sigma.asDiagonal() * v.transpose();
  p.stretch = 0.5 * (p.stretch + p.stretch.transpose()).eval();
  p.signed_singular_values = sigma;
  return p;
}

Mat3 polar_rotation_differential(const PolarRotation& polar, const Mat3& deformation_change) {
  // From dF = dR S + R dS with Rᵀ dR = [w]× skew and dS symmetric:
  // Rᵀ dF − (Rᵀ dF)ᵀ = [w]× S + S [w]× = [(tr S · I − S) w]×.
  const Mat3 a = polar.rotation.transpose() * deformation_change;
  const Vec3 skew(a(2, 1) - a(1, 2), a(0, 2) - a(2, 0), a(1, 0) - a(0, 1));
  const Mat3 system = polar.stretch.trace() * Mat3::Identity() - polar.stretch;
  const Vec3 w = system.partialPivLu().solve(skew);
  Mat3 cross;
  cross << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return polar.rotation * cross;
}

}  // namespace filosim

#include "mechanics/tet_rotation.h"

#include <cmath>

#include <Eigen/LU>
#include <Eigen/SVD>

namespace filosim {

namespace {

// The polar rotation by scaled Newton iteration, or nothing if it does not settle.
bool newton_polar_rotation(const Mat3& f, Mat3& rotation) {
  Mat3 x = f;
  for (int k = 0; k < 30; ++k) {
    // X⁻ᵀ = [x1 × x2, x2 × x0, x0 × x1] / det X for X = [x0, x1, x2]: the cofactors give the
    // determinant too, one division per step.
    Mat3 cofactors;
    cofactors.col(0) = x.col(1).cross(x.col(2));
    cofactors.col(1) = x.col(2).cross(x.col(0));
    cofactors.col(2) = x.col(0).cross(x.col(1));
    const double det = x.col(0).dot(cofactors.col(0));
    // The scaling speeds up the first steps of a large stretch; near a rotation it is 1.
    const double gamma = std::abs(det - 1.0) > 1e-3 ? std::cbrt(1.0 / std::abs(det)) : 1.0;
    const Mat3 next = (0.5 * gamma) * x + (0.5 / (gamma * det)) * cofactors;
    const double change = (next - x).cwiseAbs().maxCoeff();
    x = next;
    // The error after a step is about the square of the step before it times a constant that
    // grows with F's condition (quadratic convergence), so a step of 1e-11 leaves x at
    // rounding level for every F that the determinant test lets through.
    if (change <= 1e-11) {
      rotation = x;
      return true;
    }
  }
  return false;
}

PolarRotation svd_polar_rotation(const Mat3& deformation_gradient) {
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
  return p;
}

}  // namespace

PolarRotation polar_rotation(const Mat3& deformation_gradient) {
  const Mat3& f = deformation_gradient;
  // |F|³/3^(3/2) bounds det F (AM–GM on the singular values), so the test is scale-free.
  const double norm = f.norm();
  PolarRotation p;
  if (f.determinant() > 1e-3 * norm * norm * norm / 5.196152422706632 &&
      newton_polar_rotation(f, p.rotation)) {
    p.stretch = p.rotation.transpose() * f;
    p.stretch = 0.5 * (p.stretch + p.stretch.transpose()).eval();
    return p;
  }
  return svd_polar_rotation(f);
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

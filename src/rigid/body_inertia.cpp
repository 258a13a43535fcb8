#include "rigid/body_inertia.h"

#include <Eigen/Eigenvalues>
#include <stdexcept>

namespace filosim::rigid {

BodyInertia body_inertia(const TetMesh& mesh) {
  BodyInertia out;
  double volume = 0.0;
  Vec3 first = Vec3::Zero();
  for (Eigen::Index t = 0; t < mesh.tet_count(); ++t) {
    const Vec3 a = mesh.rest_positions.col(mesh.tets(0, t));
    const Mat3 e =
        (Mat3() << mesh.rest_positions.col(mesh.tets(1, t)) - a,
         mesh.rest_positions.col(mesh.tets(2, t)) - a, mesh.rest_positions.col(mesh.tets(3, t)) - a)
            .finished();
    const double v = e.determinant() / 6.0;
    volume += v;
    first += v * (4.0 * a + e.rowwise().sum()) / 4.0;
  }
  if (!(volume > 0.0)) throw std::invalid_argument("body_inertia: the mesh has no volume");
  out.volume_um3 = volume;
  out.centroid_um = first / volume;
  // Second moment about the centroid: for a tetrahedron with vertices x_i (relative to the
  // centroid) ∫ x xᵀ dV = V/20 (Σ x_i x_iᵀ + s sᵀ), s = Σ x_i.
  Mat3 second = Mat3::Zero();
  for (Eigen::Index t = 0; t < mesh.tet_count(); ++t) {
    Vec3 x[4];
    for (int i = 0; i < 4; ++i) x[i] = mesh.rest_positions.col(mesh.tets(i, t)) - out.centroid_um;
    const double v =
        (Mat3() << x[1] - x[0], x[2] - x[0], x[3] - x[0]).finished().determinant() / 6.0;
    const Vec3 s = x[0] + x[1] + x[2] + x[3];
    Mat3 sum = s * s.transpose();
    for (const Vec3& xi : x) sum += xi * xi.transpose();
    second += v / 20.0 * sum;
  }
  const Mat3 inertia = second.trace() * Mat3::Identity() - second;
  Eigen::SelfAdjointEigenSolver<Mat3> eig(inertia);
  out.principal_moments_um5 = eig.eigenvalues();
  out.principal_axes = eig.eigenvectors();
  if (out.principal_axes.determinant() < 0.0) out.principal_axes.col(2) *= -1.0;
  return out;
}

}  // namespace filosim::rigid

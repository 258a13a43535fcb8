#include "mechanics/beam_mass.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cassert>
#include <numbers>

namespace filosim {
namespace {

/// Inertia about its end node of half an element (axis `tangent`, length half_length).
Mat3 half_element_inertia(double mass, double radius, double half_length, const Vec3& tangent) {
  const Mat3 axial = tangent * tangent.transpose();
  const double across = mass * (radius * radius / 4 + half_length * half_length / 3);
  return mass * radius * radius / 2 * axial + across * (Mat3::Identity() - axial);
}

}  // namespace

std::vector<BeamNodeMass> beam_lumped_masses(const Mat3X& rest_positions,
                                             const std::vector<Quat>& rest_rotations,
                                             double radius_um, double density_mg_per_um3,
                                             const std::vector<Mat6>& stiffness_diagonal,
                                             double floor_coefficient) {
  const Eigen::Index n = rest_positions.cols();
  assert(n >= 2 && static_cast<Eigen::Index>(rest_rotations.size()) == n &&
         static_cast<Eigen::Index>(stiffness_diagonal.size()) == n);
  assert(radius_um > 0 && density_mg_per_um3 > 0 && floor_coefficient >= 0);
  std::vector<BeamNodeMass> nodes(n);
  std::vector<Mat3> inertia_world(n, Mat3::Zero());
  const double area = std::numbers::pi * radius_um * radius_um;
  for (Eigen::Index e = 0; e + 1 < n; ++e) {
    const Vec3 chord = rest_positions.col(e + 1) - rest_positions.col(e);
    const double length = chord.norm();
    const double half_mass = 0.5 * density_mg_per_um3 * area * length;
    const Mat3 inertia = half_element_inertia(half_mass, radius_um, length / 2, chord / length);
    for (const Eigen::Index i : {e, e + 1}) {
      nodes[i].mass_mg += half_mass;
      inertia_world[i] += inertia;
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    BeamNodeMass& node = nodes[i];
    const Mat3 r = rest_rotations[i].toRotationMatrix();
    node.inertia_local = r.transpose() * inertia_world[i] * r;
    const Eigen::SelfAdjointEigenSolver<Mat3> translational(
        stiffness_diagonal[i].topLeftCorner<3, 3>(), Eigen::EigenvaluesOnly);
    const double mass_floor = floor_coefficient * translational.eigenvalues().maxCoeff();
    if (node.mass_mg < mass_floor) {
      node.mass_mg = mass_floor;
      node.floored = true;
    }
    const Mat3 rotational = r.transpose() * stiffness_diagonal[i].bottomRightCorner<3, 3>() * r;
    for (int k = 0; k < 3; ++k) {
      const double deficit = floor_coefficient * rotational(k, k) - node.inertia_local(k, k);
      if (deficit > 0) {
        node.inertia_local(k, k) += deficit;
        node.floored = true;
      }
    }
  }
  return nodes;
}

}  // namespace filosim

#pragma once
// Random tetrahedra and deformations for the element tests, from seeded streams.
#include <string>
#include <vector>

#include "common/random.h"
#include "mechanics/tet_element.h"

namespace filosim::test {

/// A uniformly random rotation.
Mat3 random_rotation(RandomStream& random);

/// A positively oriented rest tetrahedron of edge ~edge_um: a regular one, perturbed.
Mat34 random_rest_tet(RandomStream& random, double edge_um = 1.0);

/// A deformation gradient Q₁ diag(s) Q₂ with random rotations and the given (signed) stretches.
Mat3 deformation_with_stretches(RandomStream& random, const Vec3& stretches);

/// Node positions x = F X + t.
Mat34 deform(const Mat34& rest, const Mat3& f, const Vec3& translation);

/// 12-vector view of a 3×4 matrix (node-major), and back.
inline Vec12 flatten(const Mat34& m) { return Eigen::Map<const Vec12>(m.data()); }
inline Mat34 unflatten(const VecX& v) { return Eigen::Map<const Mat34>(v.data()); }

/// A rest element and a deformed state of it, with the central-difference step for it.
struct TetSample {
  std::string kind;
  TetRestData rest;
  Mat34 x;
  double step;  ///< finite-difference step [µm]
};

/// Twenty random elements of each kind (moderately deformed, nearly flat, inverted, slivers at
/// rest deformed); every deformation also rotates and translates.
std::vector<TetSample> tet_samples();

}  // namespace filosim::test

#pragma once
// The rotation of a corotational tetrahedron: R = polar(F) through the SVD, with the inversion
// fix of Irving, Teran & Fedkiw 2004 (Sect. 5): when det F < 0 the rotation stays proper
// (det R = +1) and the smallest singular value carries the sign, so an inverted element is
// seen as compressed through zero volume and pushes back, instead of being a reflection that
// the linear law finds at rest.
#include "common/types.h"

namespace filosim {

/// F = R S with R a proper rotation and S = Rᵀ F symmetric (S has a negative eigenvalue when
/// F is inverted).
struct PolarRotation {
  Mat3 rotation;  ///< R, det R = +1
  Mat3 stretch;   ///< S = Rᵀ F, symmetric (symmetrised against roundoff)
  Vec3
      signed_singular_values;  ///< Σ̂ of F = U Σ̂ Vᵀ, descending in magnitude; last < 0 iff det F < 0
};

/// The polar rotation of a 3×3 deformation gradient (any F, inverted and singular included).
PolarRotation polar_rotation(const Mat3& deformation_gradient);

/// dR for a change dF of F = R S: dR = R [w]×, (tr S · I − S) w = vee(Rᵀ dF − dFᵀ R).
/// Defined where no two signed singular values sum to zero (otherwise R is not differentiable).
Mat3 polar_rotation_differential(const PolarRotation& polar, const Mat3& deformation_change);

}  // namespace filosim

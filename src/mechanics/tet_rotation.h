#pragma once
// The rotation of a corotational tetrahedron: R = polar(F), with the inversion fix of Irving,
// Teran & Fedkiw 2004 (Sect. 5): when det F < 0 the rotation stays proper (det R = +1) and the
// smallest singular value carries the sign, so an inverted element is seen as compressed
// through zero volume and pushes back, instead of being a reflection that the linear law finds
// at rest.
//
// Where F is well away from singular (det F > 10⁻³ |F|³/3^(3/2), every element a body keeps
// in shape) R is the limit of the scaled Newton iteration X ← ½ (γ X + X⁻ᵀ/γ),
// γ = |det X|^(−1/3) (Higham 1986; Byers & Xu 2008): quadratic, 4–6 iterations of a 3×3
// inverse, where the Jacobi SVD costs several times more and was a third of a body's step.
// Elsewhere, and if the iteration has not settled in 30 steps, the SVD decides.
#include "common/types.h"

namespace filosim {

/// F = R S with R a proper rotation and S = Rᵀ F symmetric (S has a negative eigenvalue when
/// F is inverted).
struct PolarRotation {
  Mat3 rotation;  ///< R, det R = +1
  Mat3 stretch;   ///< S = Rᵀ F, symmetric (symmetrised against roundoff); det S = det F
};

/// The polar rotation of a 3×3 deformation gradient (any F, inverted and singular included).
PolarRotation polar_rotation(const Mat3& deformation_gradient);

/// dR for a change dF of F = R S: dR = R [w]×, (tr S · I − S) w = vee(Rᵀ dF − dFᵀ R).
/// Defined where no two signed singular values sum to zero (otherwise R is not differentiable).
Mat3 polar_rotation_differential(const PolarRotation& polar, const Mat3& deformation_change);

}  // namespace filosim

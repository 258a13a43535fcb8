#pragma once
// The corotational linear P1 tetrahedron as pure functions of its four nodes (paper Sect. 2.2;
// Müller & Gross 2004; docs/architecture.md "Tet bodies"). Local DoFs are the 12 node coordinates,
// node-major (x0, y0, z0, x1, ...), i.e. the column-major storage of a 3×4 matrix.
//
// With R = polar(F) (tet_rotation.h) and the corotated displacement u = Rᵀx − X:
//   energy  E = ½ uᵀ K_e u = V ψ(S),  ψ(S) = μ |S − I|² + ½ λ tr(S − I)²,  S = RᵀF
//   force   f = −R K_e u = −∂E/∂x (exact for isotropic linear elasticity: ∂ψ/∂F = R σ(S − I),
//           the ∂R/∂x terms vanish)
//   tangent R K_e Rᵀ, the symmetric positive semidefinite approximation the system uses; the
//           consistent tangent −∂f/∂x adds the ∂R/∂x terms (for tests and reference).
// Sign convention (mechanics/component.h): stiffness = −∂f/∂x.
#include "common/types.h"
#include "mechanics/material.h"
#include "mechanics/tet_rotation.h"

namespace filosim {

using Mat34 = Eigen::Matrix<double, 3, 4>;  ///< one column per node of a tetrahedron

/// What an element keeps from its rest shape.
struct TetRestData {
  Mat34 rest_positions;     ///< X [µm], positively oriented
  Mat3 inverse_rest_shape;  ///< D_m⁻¹, D_m = [X1 − X0, X2 − X0, X3 − X0] [1/µm]
  Mat34 shape_gradients;    ///< ∇N_a at rest, column a [1/µm]; the columns sum to zero
  double volume_um3 = 0.0;  ///< det(D_m) / 6 [µm³], > 0
};

/// Rest data of a tetrahedron; throws NumericalError unless its volume is positive.
TetRestData tet_rest_data(const Mat34& rest_positions);

/// K_e at rest [pN/µm], 12×12, SPSD with the six rigid modes in its kernel.
Mat12 tet_rest_stiffness(const TetRestData& rest, const LameParameters& lame);

/// The 3×3 block (a, b) of R K_e Rᵀ, from the rotated shape gradients G = R ∇N (3×4):
/// V (λ G_a G_bᵀ + μ G_b G_aᵀ + μ (G_a·G_b) I) [pN/µm].
Mat3 tet_stiffness_block(const Mat34& rotated_gradients, double volume_um3,
                         const LameParameters& lame, int a, int b);

/// (R K_e Rᵀ) v for node vectors v (3×4), the blocks of tet_stiffness_block applied without
/// forming them: with H = Σ_b v_b G_bᵀ, column a is V σ G_a, σ = λ tr(H) I + μ (H + Hᵀ) (the
/// small-strain stress of the displacement gradient H in world axes). About 90 multiply-adds
/// against 144 for the 12×12 product and 300 to form the blocks [pN/µm · v].
Mat34 tet_stiffness_product(const Mat34& rotated_gradients, double volume_um3,
                            const LameParameters& lame, const Mat34& v);

/// F = D_s D_m⁻¹ for node positions x (3×4) [µm].
Mat3 tet_deformation_gradient(const TetRestData& rest, const Mat34& x);

/// Elastic energy [pN·µm].
double tet_energy(const TetRestData& rest, const LameParameters& lame, const Mat34& x);
/// The same from the polar decomposition of the element's F (as tet_force takes it).
double tet_energy(const TetRestData& rest, const LameParameters& lame, const PolarRotation& polar);
/// Nodal elastic forces f = −R K_e (Rᵀx − X) [pN], 3×4.
Mat34 tet_force(const TetRestData& rest, const LameParameters& lame, const Mat34& x);
/// The same with the rotation already known (the body computes it once per element and step).
Mat34 tet_force(const TetRestData& rest, const LameParameters& lame, const PolarRotation& polar);
/// The assembled tangent R K_e Rᵀ [pN/µm], 12×12, SPSD.
Mat12 tet_stiffness(const TetRestData& rest, const LameParameters& lame, const Mat34& x);
/// The consistent tangent −∂f/∂x [pN/µm], 12×12, with the ∂R/∂x terms (for tests/reference).
Mat12 tet_consistent_stiffness(const TetRestData& rest, const LameParameters& lame, const Mat34& x);

/// The small-strain stress σ = 2μ (S − I) + λ tr(S − I) I in the element's rotated frame [Pa].
Mat3 tet_corotated_stress(const LameParameters& lame, const PolarRotation& polar);
/// von Mises equivalent stress √(3/2 s:s), s the deviator of σ [Pa] (frame independent).
double tet_von_mises_stress(const TetRestData& rest, const LameParameters& lame, const Mat34& x);
double von_mises_stress(const Mat3& stress);

}  // namespace filosim

#pragma once
// Drag of the surrounding medium on a filopodium (docs/scene-format.md, [medium]), by the
// resistive-force theory of a slender rod: each stretch of the centreline feels a force
// opposite to its velocity, with a coefficient per unit length that depends on whether it moves
// along or across the rod. The coefficients are those of a straight rod of length L and radius
// r in a fluid of viscosity μ (Howard, "Mechanics of Motor Proteins and the Cytoskeleton",
// 2001, ch. 6):
//     along   ξ∥ = 2πμ / (ln(L/2r) − 0.2),    across  ξ⊥ = 4πμ / (ln(L/2r) + 0.84),
//     spin about the axis  ξ_s = 4πμ r²  (per unit length).
// The logarithm is held at 1 or more: below L = 2e r a rod is no longer slender and the
// theory's error is of order one anyway.
//
// Why a drag at all: at cell scale the medium, not inertia, is what resists motion (Reynolds
// number ~10⁻⁶). With it the slow modes of a filopodium relax without ringing even in a scene
// with no Rayleigh damping, and its rigid motions are held by h Ξ as well as by the mass
// floor. For a paper filopodium (L = 2 µm, r = 0.15 µm) in water, ξ⊥ L ≈ 9·10⁻³ pN·s/µm:
// against its bending stiffness 3EI/L³ ≈ 75 pN/µm that is a relaxation time of about 0.1 ms.
// Cell bodies get no drag: 6πμR over E R gives them a relaxation time of about 2 µs.
#include <vector>

#include "common/types.h"

namespace filosim {

/// Drag coefficients per unit length of a slender rod [pN·s/µm², and pN·s for the spin].
struct SlenderRodDrag {
  double along = 0.0;   ///< ξ∥
  double across = 0.0;  ///< ξ⊥
  double spin = 0.0;    ///< ξ_s, torque per unit length per angular velocity about the axis
  bool any() const { return along > 0 || across > 0 || spin > 0; }
};

/// viscosity_pa_s >= 0 (0: no drag), length_um > 0, radius_um > 0.
SlenderRodDrag slender_rod_drag(double viscosity_pa_s, double length_um, double radius_um);

/// Node i's 6×6 block of the drag matrix Ξ of a chain at node positions x (3×n, n >= 2), in
/// world axes: node i stands for the length ℓ_i, half of each segment it ends, along its
/// tangent t_i (the mean direction of those segments), and gets
///     translation  ℓ_i (ξ∥ t tᵀ + ξ⊥ (I − t tᵀ)),
///     rotation     ℓ_i ξ_s t tᵀ + ξ⊥ ℓ_i³/12 (I − t tᵀ)
/// (a stretch of length ℓ_i turning across its axis about its middle). Symmetric PSD; Ξ is
/// block diagonal.
Mat6 beam_drag_block(const Mat3X& positions, Eigen::Index i, const SlenderRodDrag& drag);
/// All n blocks.
std::vector<Mat6> beam_drag_blocks(const Mat3X& positions, const SlenderRodDrag& drag);

}  // namespace filosim

#pragma once
// Lumped mass and rotational inertia of a beam chain's nodes, with the numerical mass floor
// (docs/architecture.md, "Scale warning"; docs/scene-format.md, solver.min_mass_ratio).
//
// Physical: each element of rest length L gives half its mass ρAL to each end node, and the
// inertia of that half (a solid cylinder of radius r and length L/2 turning about the node:
// m r²/2 about the axis, m (r²/4 + L²/12) across it). At cell scale this is 10⁻¹² of h²K, so
// both are raised to the floor c h² K_ii of the rest stiffness diagonal:
//  - translation: the node's mass stays isotropic (a rigid translation keeps one momentum
//    whatever the orientation), m ≥ c h² λ_max(K_tt), which bounds every K_ii of the node's
//    3×3 translational block in any axes;
//  - rotation: the inertia tensor is kept in node axes (it turns with the node) and each of its
//    diagonal entries is raised to c h² (Rᵀ K_θθ R)_kk, the rest stiffness about that node axis.
#include <vector>

#include "common/types.h"

namespace filosim {

struct BeamNodeMass {
  double mass_mg = 0.0;               ///< translational, isotropic [mg]
  Mat3 inertia_local = Mat3::Zero();  ///< rotational, node axes [mg·µm²], SPD
  bool floored = false;               ///< the floor raised the mass or an inertia entry
};

/// Masses of the nodes of a chain with rest positions (3×n) and rest node rotations, radius
/// radius_um > 0 and density density_mg_per_um3 > 0, floored with coefficient
/// floor_coefficient = c h² >= 0 [s²] against the rest stiffness diagonal blocks
/// stiffness_diagonal[i] (6×6: translation, rotation; world axes, PSD).
std::vector<BeamNodeMass> beam_lumped_masses(const Mat3X& rest_positions,
                                             const std::vector<Quat>& rest_rotations,
                                             double radius_um, double density_mg_per_um3,
                                             const std::vector<Mat6>& stiffness_diagonal,
                                             double floor_coefficient);

}  // namespace filosim

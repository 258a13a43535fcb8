#pragma once
// How a beam chain relaxes, and the part of the mass floor it can carry without ringing
// (docs/architecture.md, "Overdamped, always").
//
// The numerical mass floor (beam_mass.h) raises each node's mass to c h² times its rest
// stiffness diagonal, which for a chain is the axial stiffness EA/l of its segments. The
// chain's slowest mode, bending about its root, is (L/l)³ times softer than that: a 35-segment
// filopodium's floored bending mode has a damping ratio of 0.12 under the paper's Rayleigh
// damping, and its tip swings by ±10 % of the deflection for half a minute. So the floor is
// lowered, as one factor s on every node's floor excess (mass and rotational inertia),
//     M(s) = M_physical + s (M_floored − M_physical),
// to the largest s in [0, 1] at which the slowest mode of the chain clamped at its root reaches
// the damping ratio solver.filopodium_min_damping_ratio. The damping is the scene's own: Rayleigh
// r_M M + r_K K and the medium's drag Ξ (beam_drag.h). Among a filopodium's own rows this keeps
// compliances of one order: where r_K alone gives the bending mode (stiffness k) the ratio ζ,
// its modal mass is k r_K² / 4ζ², and in A = (1 + h r_M) M + (h r_K + h²) K the rigid rotation
// about the root, held by that mass alone, keeps 1 / (1 + 4ζ² h / r_K) of the bending mode's
// stiffness (0.38 at ζ = 2 and the paper's h and r_K). Against the bodies around it, it does
// not: a light filopodium pinched between two stiff bodies makes their contact rows nearly
// dependent, which is why the scene default keeps the floor whole (docs/architecture.md,
// "Overdamped, always").
#include <optional>
#include <vector>

#include "common/types.h"
#include "mechanics/block_tridiagonal.h"
#include "mechanics/mode_damping.h"

namespace filosim {

/// The dynamics of a chain at rest: K (block tridiagonal, n blocks), per-node 6×6 mass blocks
/// and drag blocks (world axes), and the Rayleigh coefficients.
struct ChainDynamics {
  BlockTridiagonal stiffness;
  std::vector<Mat6> mass;
  std::vector<Mat6> drag;
  double rayleigh_mass_per_s = 0.0;
  double rayleigh_stiffness_s = 0.0;
};

/// The slowest mode of the chain with node 0 clamped: the lowest eigenpair of K φ = ω² M φ over
/// nodes 1..n−1 by inverse iteration with K's block factorisation, and its modal mass (1, φ
/// M-normalised), stiffness ω² and damping r_M + r_K ω² + φᵀΞφ. Nothing when the clamped K is
/// not positive definite.
std::optional<ModeDamping> slowest_clamped_mode(const ChainDynamics& chain);

struct FloorScale {
  double scale = 1.0;               ///< s in [0, 1]
  std::optional<ModeDamping> mode;  ///< the slowest mode with M(s)
};

/// The largest s in [0, 1] with which the slowest clamped mode of `chain` with mass blocks
/// M(s) = physical + s (floored − physical) has a damping ratio >= min_damping_ratio (> 0), to
/// 0.1 %. s = 1 when the whole floor already reaches it, and also when not even s = 0 does (no
/// damping, or physical masses too large for it): lowering the floor would then only spoil the
/// conditioning.
FloorScale overdamping_floor_scale(ChainDynamics chain, const std::vector<Mat6>& physical,
                                   const std::vector<Mat6>& floored, double min_damping_ratio);

}  // namespace filosim

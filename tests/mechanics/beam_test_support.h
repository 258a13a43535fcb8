#pragma once
// Shared pieces of the beam tests: the paper's filopodium material, chain shapes with twist-free
// frames, and the perturbation δ = (δx_a, δθ_a, δx_b, δθ_b) of an element state.
#include <vector>

#include "common/random.h"
#include "common/types.h"
#include "mechanics/beam_chain.h"
#include "mechanics/beam_element.h"
#include "scene/scene.h"

namespace filosim::test {

/// The paper's filopodium (Sect. 3): E = 500 kPa, ν = 0.4, Rayleigh 0.1 1/s and 0.1 s,
/// density 1000 kg/m³.
Material paper_filopodium_material();

/// Node positions and frames (local x = tangent) of a chain; twist-free.
struct ChainShape {
  Mat3X positions;
  std::vector<Quat> rotations;
};

/// n_elements segments of length segment_um along world x from the origin.
ChainShape straight_chain(int n_elements, double segment_um);
/// A circular arc in the x–y plane turning by total_turn_rad, starting along x, with chords of
/// length segment_um (a regular polygon inscribed in the circle); node frames along the local
/// tangent of the circle.
ChainShape arc_chain(int n_elements, double segment_um, double total_turn_rad);

/// x → x + δx, q → exp(δθ) q for δ = (δx_a, δθ_a, δx_b, δθ_b).
BeamElementState perturbed(const BeamElementState& s, const VecX& delta);

/// A random rotation of angle in [0, max_angle_rad] about a uniform axis.
Quat random_rotation(RandomStream& rng, double max_angle_rad);
/// The rigid motion x → R x + t, q → R q of a state.
BeamElementState moved_rigidly(const BeamElementState& s, const Quat& rotation, const Vec3& shift);

/// One step of a chain whose node 0 is clamped at (root_x, root_q), done as the constraint
/// layer does it: free motion, then the impulse of the 6 root rows that makes node 0's
/// violation vanish, λ = −(h H A⁻¹ Hᵀ)⁻¹ δ_free, applied through apply_impulse().
StepStatus step_clamped(BeamChain& chain, double h, const Vec3& root_x, const Quat& root_q);

/// Steps the clamped chain (node 0 held at its current pose) until no node moves by more than
/// tolerance_um nor turns by more than tolerance_rad in a step; returns the number of steps, or
/// −1 if max_steps were not enough.
int relax_clamped(BeamChain& chain, double h, double tolerance_um, double tolerance_rad,
                  int max_steps);

/// The static equilibrium of the chain clamped at node 0 (eliminated) under its external
/// loads, by Newton iterations with the assembled consistent tangent (dense), the loads applied
/// in load_steps equal increments. Leaves the chain at rest there; returns the final residual
/// norm (free DoFs, pN and pN·µm together).
double solve_static_clamped(BeamChain& chain, int load_steps);

}  // namespace filosim::test

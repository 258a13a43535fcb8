#pragma once
// A filopodium as a chain of corotational Timoshenko beam elements (paper Sect. 2.2; design in
// docs/architecture.md, "Beam chains"), behind the constraint layer's Component interface.
//
// State per node: position x [µm], rotation q (unit quaternion, node axes → world), velocity
// v = (linear [µm/s], angular ω [rad/s] in world axes); generalised DoF order node by node,
// linear then angular. One step (component.h): with K the assembled Gauss–Newton tangent
// (beam_element.h), D = r_M M + r_K K + Ξ with the floored lumped masses M (beam_mass.h,
// inertia turned with the node, the floor lowered until the slowest mode is overdamped:
// beam_relaxation.h) and the medium's drag Ξ at the step's start (beam_drag.h),
//     A = (1 + h r_M) M + h Ξ + (h r_K + h²) K,
//     A Δv = h (f_ext + f_el − r_M M v − Ξ v − (r_K + h) K v),
// A block tridiagonal, factorised once per step by block Cholesky (block_tridiagonal.h).
// Positions advance by x += h v, rotations by q ← exp(h ω) q. The gyroscopic term ω × Iω is
// left out of the linearised step: the motion is quasi-static and ω small.
#include <optional>
#include <vector>

#include "common/types.h"
#include "geometry/filopodium_geometry.h"
#include "mechanics/beam_drag.h"
#include "mechanics/beam_element.h"
#include "mechanics/beam_mass.h"
#include "mechanics/block_tridiagonal.h"
#include "mechanics/component.h"
#include "mechanics/mode_damping.h"
#include "scene/scene.h"

namespace filosim {

using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// The scene's numerical and medium settings for a chain (SolverSettings, MediumSpec).
struct BeamChainSettings {
  double time_step_s = 0.01;     ///< h the mass floor is computed for [s], > 0
  double min_mass_ratio = 0.01;  ///< floor m >= ratio h² K_ii (beam_mass.h); >= 0
  /// The damping ratio the slowest clamped mode is brought to by lowering the floor
  /// (beam_relaxation.h; solver.filopodium_min_damping_ratio); 0: the floor is kept whole.
  double min_damping_ratio = 0.0;
  double medium_viscosity_pa_s = 1e-3;  ///< the drag's μ (beam_drag.h); 0: no drag
};

class BeamChain final : public Component {
 public:
  /// rest_positions: 3×n, n >= 2 [µm]; rest_rotations: n node frames, local x the centreline
  /// tangent; radius_um > 0; material: E, ν, density and Rayleigh coefficients. The masses,
  /// with their floor, and the slowest mode are computed once here.
  BeamChain(const Mat3X& rest_positions, const std::vector<Quat>& rest_rotations, double radius_um,
            const Material& material, const BeamChainSettings& settings);
  BeamChain(const FilopodiumGeometry& geometry, const Material& material,
            const BeamChainSettings& settings);

  // Component.
  Eigen::Index dof_count() const override { return 6 * node_count(); }
  /// On failure (status != ok) the state is left as it was.
  StepStatus free_motion() override;
  void solve(const Eigen::Ref<const MatX>& rhs, Eigen::Ref<MatX> out) const override;
  void apply_velocity_change(const Eigen::Ref<const VecX>& velocity_change) override;
  /// From the block factorisation, O(n) per row (BlockTridiagonalCholesky::compliance).
  MatX compliance(const SparseRowMatrix& rows) const override;
  double kinetic_energy() const override;
  double elastic_energy() const override;

  Eigen::Index node_count() const { return positions_.cols(); }
  const Mat3X& positions() const { return positions_; }
  const std::vector<Quat>& rotations() const { return rotations_; }
  const Matrix6X& velocities() const { return velocities_; }  ///< 6×n
  /// Node i's rotation at the start of the step under way or last made (q_t, before
  /// free_motion() moved it), and the rotation vector h ω its current velocity turns it by from
  /// there: within a step the node's rotation is exp(h ω) q_t, after the free motion and after
  /// every correction (apply_velocity_change()). Before the first step and after set_state(), q_t
  /// is the current rotation.
  const Quat& step_start_rotation(Eigen::Index i) const { return step_start_rotations_[i]; }
  Vec3 rotation_since_step_start(Eigen::Index i) const;
  /// Replaces the state (e.g. on resume); rotations are normalised.
  void set_state(const Mat3X& positions, const std::vector<Quat>& rotations,
                 const Matrix6X& velocities);

  /// The tip force [pN, world axes] on the last node, held until set again.
  void set_tip_force(const Vec3& force_pn);
  /// An external force [pN] and moment [pN·µm] (world axes) on one node, held until set again.
  void set_external_load(Eigen::Index node, const Vec6& force_and_moment);
  const Matrix6X& external_loads() const { return loads_; }

  /// Generalised elastic forces at the current state: 6×n (force [pN], moment [pN·µm]).
  Matrix6X elastic_forces() const;

  const BeamSection& section() const { return section_; }
  const std::vector<BeamElementRest>& elements() const { return elements_; }
  const BeamNodeMass& node_mass(Eigen::Index i) const { return masses_[i]; }
  /// Number of nodes whose mass or rotational inertia was raised to the floor.
  Eigen::Index mass_floored_nodes() const;
  /// The factor s in [0, 1] the floor excess was scaled by (beam_relaxation.h).
  double floor_scale() const { return floor_scale_; }
  /// The slowest mode of the chain clamped at its root, at rest, with the masses and damping it
  /// is stepped with; nothing if its clamped stiffness was not positive definite.
  const std::optional<ModeDamping>& slowest_mode() const { return slowest_mode_; }
  const SlenderRodDrag& drag() const { return drag_; }
  /// A of the last free_motion(), and its status.
  const BlockTridiagonal& system_matrix() const { return system_; }
  StepStatus factorization_status() const { return factor_.status(); }

  // ---- Run state: checkpoint and resume (common/state_archive.h) --------------------------
  /// Visits the state carried from one step to the next, as stored (set_state() normalises
  /// the rotations, which a bit-for-bit restore must not): positions, rotations, velocities,
  /// loads and the last step's h. A and its factor are made again by every free_motion().
  template <class Archive>
  void persist_run_state(Archive& archive) {
    archive(positions_)(rotations_)(velocities_)(loads_);
  }
  // ---- end of run state --------------------------------------------------------------------

 private:
  BeamElementState element_state(Eigen::Index e) const;
  /// Elastic energy; K (Gauss–Newton) and f_el when asked for.
  double assemble(BlockTridiagonal* stiffness, Matrix6X* forces) const;
  /// The 6×6 mass block of node i at its current rotation.
  Mat6 mass_block(Eigen::Index i) const;
  /// The current state becomes the step's start (x_t, q_t).
  void mark_step_start();
  /// x = x_t + h v, q = exp(h ω) q_t from the step's start with the current velocity v.
  void advance_from_step_start();

  BeamSection section_;
  Material material_;
  std::vector<BeamElementRest> elements_;
  std::vector<BeamNodeMass> masses_;
  SlenderRodDrag drag_;
  double floor_scale_ = 1.0;
  std::optional<ModeDamping> slowest_mode_;

  Mat3X positions_;
  std::vector<Quat> rotations_;
  Matrix6X velocities_;
  Matrix6X loads_;
  Mat3X step_start_positions_;              ///< x_t of the step under way (set by free_motion())
  std::vector<Quat> step_start_rotations_;  ///< q_t of the step under way

  double time_step_s_;  // h of every free_motion()
  BlockTridiagonal system_;
  BlockTridiagonalCholesky factor_;
};

}  // namespace filosim

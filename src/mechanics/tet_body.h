#pragma once
// A cell body: corotational linear-elastic P1 tetrahedra (tet_element.h), lumped mass with the
// numerical floor (tet_mass.h) lowered until the slowest mode is overdamped (tet_slowest_mode.h),
// Rayleigh damping D = r_M M + r_K K, linearised implicit Euler (mechanics/component.h for the
// system and its sign convention; paper Sect. 2.2–2.3), solved with CHOLMOD. A kinematic core
// (tet_core.h) is prescribed each step and eliminated, so the system over the free nodes is SPD
// with no rigid mode.
//
// Two compliance modes (solver.compliance, docs/scene-format.md):
// - exact: A is factorised every step; the free motion, the compliance H A⁻¹ Hᵀ and the
//   correction A⁻¹ Hᵀ λ all use that factor.
// - warped: the constraint layer sees Ã = R A₀ Rᵀ, with A₀ the rest system matrix (factorised
//   once) and R the block-diagonal matrix of per-node rotations (each node's rotation nearest
//   to the sum of its tetrahedra's corotational rotations at the step's start). The compliance
//   H Ã⁻¹ Hᵀ comes from A₀'s cached node blocks (rest_compliance.h) and the correction is
//   Ã⁻¹ Hᵀ λ, so the constraints are met exactly for the correction applied; what differs from
//   exact is how the correction spreads through the body (Saupin, Duriez & Cotin 2008). The
//   free motion is still the exact implicit step with this step's A, solved by conjugate
//   gradients preconditioned with Ã⁻¹ (through a float copy of A₀'s factor: a preconditioner
//   needs no more) to a relative error (energy norm) of
//   TetBodySettings::free_motion_tolerance, started from the last two steps' Δv extrapolated:
//   A and Ã differ only where element rotations differ from their nodes', so a few iterations
//   suffice (about 3 on average in the paper's two-cell scene at 1e-5). If they have not
//   converged in free_motion_max_iterations, A is factorised and solved directly;
//   last_free_motion_factorized() says so.
#include <optional>
#include <vector>

#include "geometry/tet_mesh.h"
#include "mechanics/component.h"
#include "mechanics/mode_damping.h"
#include "mechanics/rest_compliance.h"
#include "mechanics/sparse_cholesky.h"
#include "mechanics/tet_block_pattern.h"
#include "mechanics/tet_element.h"
#include "mechanics/tet_system_matrix.h"
#include "scene/scene.h"

namespace filosim {

/// The warped mode's free-motion solver (see the file comment).
inline constexpr int free_motion_max_iterations = 50;

struct TetBodySettings {
  double time_step_s = 0.01;     ///< h the mass floor is computed for [s], > 0
  double min_mass_ratio = 0.01;  ///< floor m_i >= ratio h² K_ii (SolverSettings); >= 0
  /// Kinematic nodes (select_core_nodes); empty: every node is free (the system then has the
  /// rigid modes, held only by mass).
  std::vector<Eigen::Index> core_nodes;
  ComplianceMode compliance = ComplianceMode::exact;  ///< see the file comment
  /// The damping ratio the slowest mode (core held) is brought to by lowering the floor
  /// (tet_slowest_mode.h); 0: the floor is kept whole. >= 0
  double min_damping_ratio = 2.0;
  /// warped: the free motion's conjugate gradients stop at this relative error in the energy
  /// norm (preconditioned_cg.h; scene key solver.free_motion_tolerance). In (0, 1).
  double free_motion_tolerance = 1e-5;
};

class TetBody final : public Component {
 public:
  /// mesh: rest positions [µm], which are also the initial positions; material: E, ν, density,
  /// Rayleigh coefficients as documented in scene/scene.h. Throws NumericalError for a
  /// tetrahedron of non-positive volume, a node in no tetrahedron, a bad core index or a
  /// parameter out of range (the scene loader reports bad user input before this).
  TetBody(TetMesh mesh, const Material& material, const TetBodySettings& settings);

  // Component (mechanics/component.h).
  Eigen::Index dof_count() const override { return 3 * free_node_count_; }
  StepStatus free_motion() override;
  void solve(const Eigen::Ref<const MatX>& rhs, Eigen::Ref<MatX> out) const override;
  /// exact: one forward substitution with this step's factor
  /// (SparseCholesky::inverse_quadratic_form); warped: H Ã⁻¹ Hᵀ from the rest compliance cache.
  /// solve(), compliance() and velocity_change() use the same operator (A⁻¹ or Ã⁻¹).
  MatX compliance(const SparseRowMatrix& rows) const override;
  void apply_velocity_change(const Eigen::Ref<const VecX>& velocity_change) override;
  double kinetic_energy() const override;
  double elastic_energy() const override;

  /// The first of node i's three free DoFs (x, y, z), or −1 for a core node.
  Eigen::Index dof_index(Eigen::Index node) const {
    const Eigen::Index f = free_index_[static_cast<size_t>(node)];
    return f < 0 ? -1 : 3 * f;
  }

  const TetMesh& mesh() const { return mesh_; }
  Eigen::Index node_count() const { return mesh_.node_count(); }
  const Mat3X& positions() const { return positions_; }    ///< 3×n [µm]
  const Mat3X& velocities() const { return velocities_; }  ///< 3×n [µm/s]
  void set_positions(const Mat3X& positions_um);           ///< e.g. on resume
  void set_velocities(const Mat3X& velocities_um_per_s);

  /// External nodal forces, constant until set again: 3×n [pN].
  void set_external_forces(const Mat3X& forces_pn);
  const Mat3X& external_forces() const { return external_forces_; }

  const std::vector<Eigen::Index>& core_nodes() const { return core_nodes_; }
  Vec3 rest_centroid() const { return rest_centroid_; }
  /// Where the core is at the end of the next step: core node i at rest_i + (center − rest
  /// centroid), orientation kept [µm].
  void set_core_target(const Vec3& center_um);
  /// The same for arbitrary prescribed core positions, 3×|core| in core_nodes() order [µm].
  void set_core_target_positions(const Mat3X& positions_um);
  /// Force the driver exerted on each core node over the last step (free motion plus applied
  /// impulses), 3×|core| [pN].
  Mat3X core_reaction_forces() const;

  /// Lumped masses after the floor [mg], and how many nodes the floor raised.
  const VecX& nodal_masses() const { return masses_; }
  int mass_floored_nodes() const { return raised_count_; }
  /// The factor s in [0, 1] the floor excess was scaled by (tet_slowest_mode.h).
  double mass_floor_scale() const { return floor_scale_; }
  /// The slowest mode of the free nodes with the core held, at rest, with the masses the body
  /// is stepped with; nothing without a core.
  const std::optional<ModeDamping>& slowest_mode() const { return slowest_mode_; }

  /// Elastic forces f_el at the current positions, 3×n [pN].
  Mat3X elastic_forces() const;
  /// K = Σ R K_e Rᵀ at the current positions, 3n×3n [pN/µm] (for tests and reports).
  Eigen::SparseMatrix<double> stiffness_matrix() const;
  /// A over the free DoFs (upper triangle) as last assembled for a factorisation: every
  /// free_motion() in the exact mode; in the warped mode the rest system A₀ (the free motion
  /// applies A without assembling it) unless a conjugate-gradient fallback factorised A.
  const SparseUpper& system_matrix() const { return system_.matrix(); }
  /// The last factorisation of A (every step in the exact mode, only on a conjugate-gradient
  /// fallback in the warped mode).
  const SparseCholesky& factorization() const { return cholesky_; }
  /// von Mises stress per tetrahedron at the current positions [Pa].
  VecX von_mises_stress() const;

  ComplianceMode compliance_mode() const { return compliance_mode_; }
  /// Conjugate-gradient iterations of the last free motion (0 when it was solved directly),
  /// whether it factorised A (always in the exact mode), and the nodes whose rest compliance is
  /// cached (warped mode).
  int last_free_motion_iterations() const { return last_iterations_; }
  bool last_free_motion_factorized() const { return last_factorized_; }
  Eigen::Index rest_compliance_nodes() const { return rest_compliance_.cached_nodes(); }

  // ---- Run state: checkpoint and resume (common/state_archive.h) --------------------------
  /// Visits what carries over from one step to the next and is not recomputed from it at the
  /// next step's start: positions, velocities, the drivers' last targets and reactions, the
  /// last step's h and β, the warped mode's extrapolation start and rest compliance cache. The
  /// element state is a function of the positions and is evaluated again after a restore.
  template <class Archive>
  void persist_run_state(Archive& archive) {
    archive(positions_)(velocities_)(external_forces_)(core_targets_)(core_reaction_impulses_);
    archive(last_step_s_)(last_beta_)(last_iterations_)(last_factorized_);
    archive(last_free_velocity_change_)(earlier_free_velocity_change_)(rest_compliance_);
    if constexpr (Archive::reads) state_current_ = false;
  }
  // ---- end of run state --------------------------------------------------------------------

 private:
  // Per tetrahedron at some positions: rotation, rotated shape gradients, nodal forces.
  struct ElementState {
    std::vector<PolarRotation> polar;
    std::vector<Mat34> rotated_gradients;
    std::vector<Mat34> forces;
    std::vector<double> energies;  ///< per tetrahedron [pN·µm]
  };
  void evaluate_elements(const Mat3X& x, ElementState& state) const;
  Mat34 element_positions(const Mat3X& x, size_t e) const;
  VecX gather(const std::vector<Mat34>& per_tet) const;  // per node, in tetrahedron order
  VecX mass_times(const VecX& v) const;
  // (α M + β K) Δv, 3n; K over the tetrahedra `tets` alone if given (below).
  VecX system_times(const VecX& dv, double alpha, double beta,
                    const std::vector<int>* tets = nullptr) const;
  // K v (3n) at state_'s rotations, element by element (tet_stiffness_product), without
  // assembling K: over every tetrahedron, or over `tets` alone (ascending; for a v that
  // vanishes off them, as the core's Δv off core_tets_). stiffness_row: node i's three entries
  // alone, the same bits as the full product's.
  void stiffness_times(const VecX& v, VecX& out, const std::vector<int>* tets = nullptr) const;
  Vec3 stiffness_row(const VecX& v, Eigen::Index i) const;
  Mat34 element_product(const VecX& v, size_t e) const;  // tetrahedron e's (R K_e Rᵀ) v_e
  // blocks_ and system_ = α M + β K at state_ (for a factorisation); false if not finite.
  bool assemble_system(double alpha, double beta);
  VecX free_part(const VecX& full) const;  // 3n -> dof_count()
  // The floor scale and slowest mode (tet_slowest_mode.h), from the physical masses and the
  // floored masses_, which it scales.
  void lower_mass_floor(const VecX& physical, double min_damping_ratio);
  void factorize_rest_system(double h);  // warped: A₀ for time step h
  void update_node_rotations();          // warped: node_rotations_ from state_.polar
  // warped: out = Ã⁻¹ rhs = R A₀⁻¹ Rᵀ rhs over the free DoFs, column by column.
  void warped_solve(const Eigen::Ref<const MatX>& rhs, Eigen::Ref<MatX> out) const;
  // warped: the free motion's preconditioner, out ≈ Ã⁻¹ r through the rest factor in float.
  void warped_precondition(const VecX& r, VecX& out) const;
  void rotate_free(Eigen::Ref<MatX> v, bool transpose) const;  // v ← R v or Rᵀ v
  StepStatus solve_free_motion(const VecX& b_free, double alpha, double beta, VecX& dv_free);
  // dof_count() entries -> 3n, the core's left untouched.
  void set_free_part(const Eigen::Ref<const VecX>& free, VecX& full) const;

  TetMesh mesh_;
  LameParameters lame_;
  double rayleigh_mass_per_s_;
  double rayleigh_stiffness_s_;
  double time_step_s_;  // h of every free_motion()
  std::vector<TetRestData> rest_;
  TetBlockPattern pattern_;
  std::vector<Eigen::Index> core_nodes_;
  std::vector<Eigen::Index> free_index_;  // per node, −1 for core nodes
  Eigen::Index free_node_count_ = 0;
  // Per node: its (tet, local node) pairs, 4 e + a, ascending, for the force gather.
  std::vector<int> incidence_begin_;
  std::vector<int> incidences_;
  TetSystemMatrix system_;
  SparseCholesky cholesky_;
  VecX masses_;
  int raised_count_ = 0;
  double floor_scale_ = 1.0;
  std::optional<ModeDamping> slowest_mode_;
  Vec3 rest_centroid_;

  Mat3X positions_, velocities_, external_forces_;
  Mat3X core_targets_;
  VecX core_reaction_impulses_;  // 3|core| [pN·s]
  double last_step_s_ = 0.0;
  double last_beta_ = 0.0;  // h r_K + h² of the last step
  // The element state at positions_ while state_current_ (elastic_energy() evaluates it at
  // the end of a step, the next free_motion() uses it); otherwise at the last free motion's
  // start, which the node rotations, the products with K (stiffness_times, and so the core's
  // reactions to the correction) and blocks_ were computed from.
  void update_element_state() const;
  mutable ElementState state_;
  mutable bool state_current_ = false;
  std::vector<Mat3> blocks_;    // K at those positions, when a factorisation needed it assembled
  std::vector<int> core_tets_;  // the tetrahedra with a core node, ascending
  VecX product_in_;             // the free motion's products, 3n

  ComplianceMode compliance_mode_;
  std::vector<Mat3> rest_blocks_;            // warped: K₀, for A₀ of another time step
  double rest_step_s_ = 0.0;                 // warped: the h that A₀ was built for
  mutable RestCompliance rest_compliance_;   // warped: its cache grows in compliance()
  mutable NodeGroupedRows rest_frame_rows_;  // warped: compliance()'s rows, reused
  std::vector<Mat3> node_rotations_;         // warped: per free node
  int last_iterations_ = 0;
  double free_motion_tolerance_;
  // warped: the last two free motions' Δv, extrapolated into the next one's starting guess.
  // State of the run: a resume that must reproduce a run bit for bit has to restore them.
  VecX last_free_velocity_change_, earlier_free_velocity_change_;
  bool last_factorized_ = false;
};

}  // namespace filosim

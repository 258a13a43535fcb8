#pragma once
// A filopodium as a chain of capsule rigid bodies, one per beam element, joined at the beam
// nodes by btGeneric6DofSpring2Constraint springs (docs/architecture.md, "Rigid baseline"):
// translations locked, the three rotations sprung, bending EI/L_j about the transverse axes and
// torsion GJ/L_j about the tangent, L_j the beam length the joint stands for. The root segment
// is fixed to the body (root = "clamped": btFixedConstraint) or hinged at the root node
// (root = "pinned": btPoint2PointConstraint), as the FEM roots are.
#include <memory>
#include <vector>

#include "common/types.h"
#include "geometry/filopodium_geometry.h"
#include "mechanics/beam_section.h"
#include "scene/scene.h"

class btRigidBody;
class btDiscreteDynamicsWorld;
class btTypedConstraint;
class btGeneric6DofSpring2Constraint;
class btCapsuleShape;

namespace filosim::rigid {

/// The springs of a chain, from its rest geometry and material alone (no Bullet objects).
struct ChainLayout {
  BeamSection section;
  double radius_um = 0.0;
  double density_mg_per_um3 = 0.0;
  std::vector<double> segment_lengths_um;  ///< k segments
  /// Per interior node j = 1…k−1 (index j − 1) at arc length s_j: the piece of beam
  /// I_j = [a_j, b_j] it stands for, from half-way to the previous node to half-way to the
  /// next, the first joint from the root (the root segment itself is rigid), the last to the
  /// tip. Torsion: L_j = |I_j|, exact for a constant torque. Bending: the length that carries
  /// the piece's compliance under an end load, whose moment falls linearly to the tip:
  /// L_j = ∫_{I_j} (L − s)² ds / (L − s_j)², so that a chain of any k deflects exactly as
  /// F L³/(3EI) under a small tip force (without shear, which the chain leaves out).
  std::vector<double> joint_lengths_um;
  std::vector<double> bending_lengths_um;
  double bending_stiffness(int joint) const;  ///< EI/L_j [pN·µm/rad]
  double torsion_stiffness(int joint) const;  ///< GJ/L_j [pN·µm/rad]
  double length_um() const;
};

ChainLayout chain_layout(const FilopodiumGeometry& filopodium, const Material& material);

/// How the chain is stepped: masses scaled by `mass_scale` (rigid_scaling.h), each joint's
/// spring damped critically for its own two segments, and the chain's first bending mode
/// damped critically relative to the body's motion (damp_relative_motion).
struct ChainDynamics {
  double mass_scale = 1.0;
  double substep_s = 0.0;
};

class CapsuleChain {
 public:
  /// Adds the segments and joints to `world`. `body` carries the root; `component` and the
  /// segment index go into each capsule's user indices (pair_filter.h).
  CapsuleChain(btDiscreteDynamicsWorld& world, const FilopodiumGeometry& filopodium,
               const ChainLayout& layout, const ChainDynamics& dynamics, btRigidBody& body,
               int component, int collision_group, int collision_mask);
  ~CapsuleChain();
  CapsuleChain(const CapsuleChain&) = delete;
  CapsuleChain& operator=(const CapsuleChain&) = delete;

  int segment_count() const { return static_cast<int>(segments_.size()); }
  btRigidBody& segment(int i) { return *segments_[static_cast<std::size_t>(i)]; }
  const btRigidBody& segment(int i) const { return *segments_[static_cast<std::size_t>(i)]; }

  /// The tip force (world-fixed) on the end of the last segment, for the next substep.
  void apply_tip_force(const Vec3& force_pn);
  /// Node positions 3×(k+1): node j is the start of segment j, the last node the end of the
  /// last segment.
  Mat3X node_positions() const;
  /// Node frames: each segment's rotation since rest applied to the node's rest frame.
  std::vector<Quat> node_rotations() const;
  /// Spring energy Σ ½ k θ² over the joints' three angles [pN·µm].
  double spring_energy() const;
  /// Kinetic energy with the physical masses (the scaled ones divided by mass_scale) [pN·µm].
  double physical_kinetic_energy() const;
  /// Before each substep: each segment's velocity relative to the rigid motion of the body
  /// (its velocity field at the segment's centre, its angular velocity) is multiplied by
  /// exp(−2 ω₁ dt), which damps the chain's first bending mode critically without the drag a
  /// still medium would add while the body moves (the overdamped regime, quasi-static chains).
  void damp_relative_motion();
  /// The chain's first bending mode (clamped, continuous beam of the scaled mass per length):
  /// ω₁ = 3.516 √(EI / (μ L⁴)) [rad/s].
  double first_mode_rad_per_s() const { return first_mode_; }

 private:
  btDiscreteDynamicsWorld& world_;
  btRigidBody& body_;
  ChainLayout layout_;
  double relative_factor_ = 1.0;
  double mass_scale_;
  double first_mode_ = 0.0;
  std::vector<std::unique_ptr<btCapsuleShape>> shapes_;
  std::vector<std::unique_ptr<btRigidBody>> segments_;
  std::vector<std::unique_ptr<btTypedConstraint>> constraints_;
  std::vector<btGeneric6DofSpring2Constraint*> joints_;  ///< the sprung ones, in order
  std::vector<Quat> rest_segment_rotations_, rest_node_rotations_;
};

}  // namespace filosim::rigid

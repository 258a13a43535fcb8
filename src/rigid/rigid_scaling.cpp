#include "rigid/rigid_scaling.h"

#include <BulletCollision/CollisionShapes/btCapsuleShape.h>

#include <algorithm>
#include <cmath>

namespace filosim::rigid {
namespace {

// Substeps per scene step: 20 keeps a paper filopodium's first bending mode at a time constant
// of about ten scene steps (half a frame) once the masses are scaled for the stiffest joint.
constexpr int kSubsteps = 20;
// Sweeps of the sequential-impulse solver per substep: a chain of a dozen segments hanging
// off a body millions of times heavier then holds its root within a few nm even where it is
// squeezed between two bodies (100 sweeps: 0.1 nm, at three times the cost; the sweeps are
// most of the rigid engine's time).
constexpr int kSolverIterations = 30;
// The sampling of the stiffest joint, ω dt; Bullet itself limits its springs at 0.25.
constexpr double kJointSampling = 0.2;

// The physical rotational mass one joint's spring acts on about the tangent (torsion) and a
// transverse axis (bending): each neighbouring segment's inertia about the joint (its own
// inertia as Bullet computes it, plus m (l/2)² for bending), two of them in series; the
// lighter side twice is a lower bound of that.
struct JointMasses {
  double torsion = 0.0, bending = 0.0;
};
JointMasses joint_masses(const ChainLayout& c, int joint) {
  JointMasses out{INFINITY, INFINITY};
  for (int side = 0; side < 2; ++side) {
    const double l = c.segment_lengths_um[static_cast<std::size_t>(joint + side)];
    const double mass = c.density_mg_per_um3 * c.section.area_um2 * l;
    btVector3 inertia;
    btCapsuleShapeX(c.radius_um, l).calculateLocalInertia(mass, inertia);
    out.torsion = std::min(out.torsion, 0.5 * inertia.x());
    out.bending = std::min(out.bending, 0.5 * (inertia.y() + mass * 0.25 * l * l));
  }
  return out;
}

}  // namespace

RigidScaling rigid_scaling(const Scene& scene, const std::vector<ChainLayout>& chains) {
  RigidScaling s;
  s.substeps = kSubsteps;
  s.solver_iterations = kSolverIterations;
  s.substep_s = scene.info.time_step_s / kSubsteps;
  // ω² = k / (scale · m) <= (sampling / dt)²  ⇔  scale >= k dt² / (sampling² m).
  const double dt2 = s.substep_s * s.substep_s;
  double worst = 0.0;  // max k / m over the joints, physical masses
  for (const ChainLayout& c : chains) {
    for (int j = 0; j < static_cast<int>(c.joint_lengths_um.size()); ++j) {
      const JointMasses m = joint_masses(c, j);
      worst =
          std::max({worst, c.torsion_stiffness(j) / m.torsion, c.bending_stiffness(j) / m.bending});
    }
  }
  s.mass_scale = std::max(1.0, worst * dt2 / (kJointSampling * kJointSampling));
  s.joint_sampling = std::sqrt(worst / s.mass_scale * dt2);
  return s;
}

}  // namespace filosim::rigid

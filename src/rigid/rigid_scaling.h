#pragma once
// Units, time step and mass scaling of the rigid world (docs/architecture.md, "Rigid
// baseline").
//
// The world works in filosim's own units (µm, s, pN, mg), which keep cells and filopodia at
// sizes Bullet handles well (0.1 … 10 units). What it cannot take are the real masses: a
// filopodium segment weighs ~10⁻¹¹ mg against a joint stiffness of ~10³ pN·µm/rad, a natural
// frequency of ~10⁸ rad/s, and Bullet's springs are explicit (an impulse k θ dt per substep),
// stable only for ω dt well below 1. Inertia does not matter at cell scale (the motion is
// overdamped, docs/architecture.md "Overdamped, always"), so every mass and inertia of the
// world, bodies and segments alike, is multiplied by one factor chosen so that the stiffest
// joint of the scene is sampled at ω dt = 0.2 per substep. Mass ratios stay physical; only the
// time the chains take to settle changes, and the damping (capsule_chain.h) makes that a
// fraction of a frame.
#include <vector>

#include "rigid/capsule_chain.h"
#include "scene/scene.h"

namespace filosim::rigid {

struct RigidScaling {
  int substeps = 20;            ///< Bullet steps per scene step
  double substep_s = 0.0;       ///< time_step / substeps
  double mass_scale = 1.0;      ///< factor on every physical mass and inertia, >= 1
  int solver_iterations = 30;   ///< sequential-impulse sweeps per substep
  double joint_sampling = 0.0;  ///< the stiffest joint's ω dt after scaling (<= 0.2)
};

RigidScaling rigid_scaling(const Scene& scene, const std::vector<ChainLayout>& chains);

}  // namespace filosim::rigid

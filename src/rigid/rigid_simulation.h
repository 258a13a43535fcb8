#pragma once
// The rigid-body baseline's stepper (solver.engine = "rigid"; docs/architecture.md, "Rigid
// baseline"): the scene's cells as rigid bodies (convex shapes, body_shape.h) driven along their
// trajectories (trajectory_drive.h), filopodia as sprung capsule chains (capsule_chain.h),
// obstacles as static bodies, all in one Bullet dynamics world stepped by its
// sequential-impulse solver in substeps (rigid_scaling.h). It answers what the pipeline reads
// from the FEM Simulation: one StepRecord per scene step, a Frame per output frame, the pairs
// in contact, the totals.
//
// Penetration is measured, not taken from Bullet: after every step the moved meshes and
// centrelines go through the same proximity detection as the FEM engine's
// (collision/scene_proximity.h), and max_penetration_um is the deepest negative
// surface-to-surface gap it reports.
#include <memory>
#include <string>
#include <vector>

#include "collision/contact.h"
#include "geometry/cell_geometry.h"
#include "geometry/frame.h"
#include "rigid/rigid_scaling.h"
#include "scene/scene.h"
#include "sim/step_record.h"

namespace filosim::rigid {

struct BodyShapeReport {
  std::string shape;  ///< "convex hull" or "compound" (body_shape.h)
  int pieces = 0;     ///< a compound's convex pieces (0 for a hull)
  int hull_vertices = 0;
  double hull_concavity_um = 0.0;  ///< how far the surface lies below its convex hull
  double concavity_um = 0.0;       ///< the same for the shape used
  double mass_mg = 0.0;            ///< physical (before scaling)
};

struct RigidReport {
  RigidScaling scaling;
  std::vector<BodyShapeReport> bodies;
  /// Per filopodium: 1/ω₁ of its first bending mode with the scaled masses [s].
  std::vector<double> chain_time_constants_s;
  int excluded_pairs = 0;  ///< pairs of one cell that touch at rest (pair_filter.h)
};

class RigidSimulation {
 public:
  /// Throws InputError for unreadable obstacle files.
  RigidSimulation(const Scene& scene, const Geometry& geometry);
  ~RigidSimulation();
  RigidSimulation(const RigidSimulation&) = delete;
  RigidSimulation& operator=(const RigidSimulation&) = delete;

  /// Advances one scene step (scaling.substeps Bullet substeps) and returns what it did.
  const StepRecord& step();
  const MechanicsTotals& totals() const;
  Frame frame(int index) const;
  /// The pairs of components in contact after the last step, from Bullet's contact manifolds.
  std::vector<PairContacts> contact_pairs() const;
  /// What the last step's penetration measurement detected (contacts.csv has Bullet's pairs).
  const std::vector<Contact>& last_contacts() const;
  /// Every node of a cell: the whole rigid body is driven.
  const std::vector<Eigen::Index>& core_nodes(int cell_index) const;
  /// totals() times mechanics.dynamics as Bullet's substeps and mechanics.detection as the
  /// penetration measurement.
  const RigidReport& report() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace filosim::rigid

#pragma once
// How a rigid cell body follows its trajectory (docs/architecture.md, "Rigid baseline"): before
// every substep its velocity is set to what reaches the trajectory's position at the end of
// the substep, and its angular velocity to what turns it back to its rest orientation (the FEM
// core keeps its orientation too). The body stays dynamic, so the contact solver can still
// slow it down: where the FEM bodies deform, the rigid ones lag their trajectories instead,
// and the next substeps ask for the missing distance again.
#include "common/types.h"
#include "sim/trajectory.h"

class btRigidBody;

namespace filosim::rigid {

class TrajectoryDrive {
 public:
  /// `rest_center_um`: where the body's centre of mass is at frame 0; the trajectory gives the
  /// centroid (the same point: the body frame's origin is the rest centroid).
  TrajectoryDrive(btRigidBody& body, Trajectory trajectory, const Quat& rest_orientation);

  /// Sets the velocities for a substep of `dt` seconds ending at `frame_time` (fractional
  /// frames, as Trajectory::at_frame).
  void drive(double frame_time, double dt);
  /// The trajectory's position at `frame_time` [µm].
  Vec3 target(double frame_time) const { return trajectory_.at_frame(frame_time); }

 private:
  btRigidBody& body_;
  Trajectory trajectory_;
  Quat rest_;
};

}  // namespace filosim::rigid

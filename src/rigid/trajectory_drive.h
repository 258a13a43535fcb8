#pragma once
// How a rigid cell body follows its trajectory (docs/architecture.md, "Rigid baseline"): before
// every substep its velocity is set to the trajectory's own velocity over the substep plus its
// lag behind the trajectory divided by `response_s`, and its angular velocity to its rotation
// away from its rest orientation divided by the same time (the FEM core keeps its orientation
// too). The body stays dynamic, so the contact solver can still slow it down: where the FEM
// bodies deform, the rigid ones lag their trajectories instead. Free, a body follows its
// trajectory exactly (the feed-forward velocity) and closes any lag within about
// `response_s`; pressed, it pushes with a velocity that grows with its lag. A response of one
// substep would ask for the whole lag at once: the body would jerk by tens of µm/s each
// substep against its contacts, and whip the filopodia it carries.
#include "common/types.h"
#include "sim/trajectory.h"

class btRigidBody;

namespace filosim::rigid {

class TrajectoryDrive {
 public:
  /// `rest_center_um`: where the body's centre of mass is at frame 0; the trajectory gives the
  /// centroid (the same point: the body frame's origin is the rest centroid).
  /// `response_s` > 0: the time within which a lag is closed.
  TrajectoryDrive(btRigidBody& body, Trajectory trajectory, const Quat& rest_orientation,
                  double response_s);

  /// Sets the velocities for a substep of `dt` seconds from `frame_start` to `frame_end`
  /// (fractional frames, as Trajectory::at_frame).
  void drive(double frame_start, double frame_end, double dt);
  /// The trajectory's position at `frame_time` [µm].
  Vec3 target(double frame_time) const { return trajectory_.at_frame(frame_time); }

 private:
  btRigidBody& body_;
  Trajectory trajectory_;
  Quat rest_;
  double response_s_;
};

}  // namespace filosim::rigid

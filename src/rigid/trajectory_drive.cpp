#include "rigid/trajectory_drive.h"

#include <BulletDynamics/Dynamics/btRigidBody.h>

namespace filosim::rigid {

TrajectoryDrive::TrajectoryDrive(btRigidBody& body, Trajectory trajectory,
                                 const Quat& rest_orientation)
    : body_(body), trajectory_(std::move(trajectory)), rest_(rest_orientation) {}

void TrajectoryDrive::drive(double frame_time, double dt) {
  const Vec3 target = trajectory_.at_frame(frame_time);
  const btVector3 x = body_.getCenterOfMassPosition();
  const Vec3 gap = target - Vec3(x.x(), x.y(), x.z());
  body_.setLinearVelocity(btVector3(gap.x(), gap.y(), gap.z()) / dt);
  const btQuaternion q = body_.getOrientation();
  // The rotation that takes the body back to rest, as an axis-angle vector.
  const Eigen::AngleAxisd back(rest_ * Quat(q.w(), q.x(), q.y(), q.z()).conjugate());
  const Vec3 w = back.angle() * back.axis() / dt;
  body_.setAngularVelocity(btVector3(w.x(), w.y(), w.z()));
}

}  // namespace filosim::rigid

#include "rigid/trajectory_drive.h"

#include <BulletDynamics/Dynamics/btRigidBody.h>

namespace filosim::rigid {

TrajectoryDrive::TrajectoryDrive(btRigidBody& body, Trajectory trajectory,
                                 const Quat& rest_orientation, double response_s)
    : body_(body),
      trajectory_(std::move(trajectory)),
      rest_(rest_orientation),
      response_s_(response_s) {}

void TrajectoryDrive::drive(double frame_start, double frame_end, double dt) {
  const Vec3 start = trajectory_.at_frame(frame_start);
  const btVector3 x = body_.getCenterOfMassPosition();
  const Vec3 lag = start - Vec3(x.x(), x.y(), x.z());
  const Vec3 v = (trajectory_.at_frame(frame_end) - start) / dt + lag / response_s_;
  body_.setLinearVelocity(btVector3(v.x(), v.y(), v.z()));
  const btQuaternion q = body_.getOrientation();
  // The rotation that takes the body back to rest, as an axis-angle vector.
  const Eigen::AngleAxisd back(rest_ * Quat(q.w(), q.x(), q.y(), q.z()).conjugate());
  const Vec3 w = back.angle() * back.axis() / response_s_;
  body_.setAngularVelocity(btVector3(w.x(), w.y(), w.z()));
}

}  // namespace filosim::rigid

#pragma once
// Bullet's dynamics world for the rigid baseline: btDiscreteDynamicsWorld (double precision)
// with the sequential-impulse solver, no gravity (cells are driven, not dropped), the pair
// filter of the scene's collision classes, and a fixed substep (rigid_scaling.h).
#include <memory>

class btBroadphaseInterface;
class btCollisionConfiguration;
class btCollisionDispatcher;
class btDiscreteDynamicsWorld;
class btOverlapFilterCallback;
class btSequentialImpulseConstraintSolver;

namespace filosim::rigid {

class RigidWorld {
 public:
  /// `filter` must outlive the world.
  RigidWorld(int solver_iterations, btOverlapFilterCallback& filter);
  ~RigidWorld();
  RigidWorld(const RigidWorld&) = delete;
  RigidWorld& operator=(const RigidWorld&) = delete;

  btDiscreteDynamicsWorld& world() { return *world_; }
  const btDiscreteDynamicsWorld& world() const { return *world_; }
  btCollisionDispatcher& dispatcher() { return *dispatcher_; }
  const btCollisionDispatcher& dispatcher() const { return *dispatcher_; }
  /// One substep of `dt` seconds (collision detection, sequential impulses, integration).
  void step(double dt);

 private:
  std::unique_ptr<btCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
};

}  // namespace filosim::rigid

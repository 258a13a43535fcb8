#include "rigid/rigid_world.h"

#include <btBulletDynamicsCommon.h>

namespace filosim::rigid {

RigidWorld::RigidWorld(int solver_iterations, btOverlapFilterCallback& filter)
    : configuration_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(std::make_unique<btCollisionDispatcher>(configuration_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btSequentialImpulseConstraintSolver>()),
      world_(std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                       solver_.get(), configuration_.get())) {
  world_->setGravity(btVector3(0, 0, 0));
  world_->getPairCache()->setOverlapFilterCallback(&filter);
  btContactSolverInfo& info = world_->getSolverInfo();
  info.m_numIterations = solver_iterations;
  // Penetrations are undone by a separate position pass (split impulse), so that pushing two
  // bodies apart adds no velocity that the drive would then have to take back.
  info.m_splitImpulse = true;
  info.m_splitImpulsePenetrationThreshold = 0.0;
  // Sweeps stop early only when nothing changes any more.
  info.m_leastSquaresResidualThreshold = 0.0;
}

RigidWorld::~RigidWorld() = default;

void RigidWorld::step(double dt) {
  // maxSubSteps = 0: exactly one internal step of length dt, no interpolation.
  world_->stepSimulation(dt, 0, dt);
}

}  // namespace filosim::rigid

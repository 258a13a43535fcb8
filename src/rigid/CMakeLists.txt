# The rigid-body baseline (solver.engine = "rigid"; docs/architecture.md, "Rigid baseline"):
# the same scene stepped by Bullet's own dynamics world and sequential-impulse solver.
filosim_add_module(rigid
  SOURCES body_inertia.cpp body_hull.cpp capsule_chain.cpp pair_filter.cpp rigid_scaling.cpp
          rigid_simulation.cpp rigid_world.cpp static_obstacles.cpp trajectory_drive.cpp
  PUBLIC_DEPS filosim::sim filosim::collision filosim::geometry filosim::scene filosim::common
              ext::bullet)

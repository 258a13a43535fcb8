# The rigid-body baseline (solver.engine = "rigid"; docs/architecture.md, "Rigid baseline"):
# the same scene stepped by Bullet's own dynamics world and sequential-impulse solver. HACD,
# the approximate convex decomposition of concave bodies, comes with Bullet's extras
# (libbullet-extras-dev), in double precision like the rest.
find_library(FILOSIM_BULLET_HACD HACD-float64 REQUIRED)
filosim_add_module(rigid
  SOURCES body_inertia.cpp body_shape.cpp capsule_chain.cpp pair_filter.cpp rigid_scaling.cpp
          rigid_simulation.cpp rigid_world.cpp static_obstacles.cpp trajectory_drive.cpp
  PUBLIC_DEPS filosim::sim filosim::collision filosim::geometry filosim::scene filosim::common
              ext::bullet
  PRIVATE_DEPS ${FILOSIM_BULLET_HACD})

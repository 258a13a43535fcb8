set(FILOSIM_SIM_TEST_SUPPORT sim_fixtures.cpp surface_audit.cpp)

filosim_add_test_suite(sim
  SOURCES ${FILOSIM_SIM_TEST_SUPPORT}
          ../mechanics/linear_test_component.cpp
          test_deferred_rows.cpp
          test_drivers.cpp
          test_core_trajectory.cpp
          test_filopodium_contact.cpp
          test_pinned_swing.cpp
          test_roots.cpp
          test_slender_cantilever.cpp
          test_infeasible.cpp
          test_sphere_contact.cpp
  LIBS filosim::sim filosim::geometry filosim::scene)

# Fine meshes and long runs (minutes).
filosim_add_test_suite(sim_heavy
  SOURCES ${FILOSIM_SIM_TEST_SUPPORT}
          graded_ball.cpp
          test_hertz.cpp
          test_mass_floor.cpp
          test_sofa_spheres.cpp
  LIBS filosim::sim filosim::geometry filosim::scene
  LABELS heavy
  TIMEOUT 1800)

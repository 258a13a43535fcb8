# The rigid baseline: the capsule chain against the beam, rigid bodies that never deform.
filosim_add_test_suite(rigid
  SOURCES test_capsule_chain.cpp test_rigid_bodies.cpp
  LIBS filosim::rigid filosim::geometry filosim::scene)

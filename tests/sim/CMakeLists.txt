filosim_add_test_suite(sim
  SOURCES test_drivers.cpp
  LIBS filosim::sim)

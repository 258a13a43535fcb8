filosim_add_test_suite(common
  SOURCES test_gradient_noise.cpp test_random.cpp test_units.cpp test_error.cpp
          test_state_archive.cpp
  LIBS filosim::common)

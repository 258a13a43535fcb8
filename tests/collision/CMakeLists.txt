filosim_add_test_suite(collision
  SOURCES oracle.cpp test_shapes.cpp test_random_pairs.cpp test_degenerate.cpp
  LIBS filosim::collision)

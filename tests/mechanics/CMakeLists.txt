filosim_add_test_suite(mechanics
  SOURCES linear_test_component.cpp random_lcp.cpp
          test_pgs.cpp
  LIBS filosim::mechanics ext::tbb)

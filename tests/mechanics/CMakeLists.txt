filosim_add_test_suite(mechanics
  SOURCES beam_test_support.cpp test_rotation.cpp test_beam_section.cpp test_beam_element.cpp test_block_tridiagonal.cpp
          test_beam_cantilever.cpp test_beam_chain.cpp
  LIBS filosim::mechanics)

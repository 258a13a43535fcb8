filosim_add_test_suite(mechanics
  SOURCES beam_test_support.cpp test_rotation.cpp test_beam_section.cpp test_beam_element.cpp
  LIBS filosim::mechanics)

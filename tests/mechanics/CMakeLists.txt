filosim_add_test_suite(mechanics
  SOURCES tet_test_elements.cpp
          tet_test_meshes.cpp
          test_tet_element.cpp
  LIBS filosim::mechanics)

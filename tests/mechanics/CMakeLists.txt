filosim_add_test_suite(mechanics
  SOURCES tet_test_elements.cpp
          tet_test_meshes.cpp
          test_sparse_cholesky.cpp
          test_tet_body.cpp
          test_tet_conditioning.cpp
          test_tet_element.cpp
          test_tet_patch.cpp
  LIBS filosim::mechanics ext::tbb)

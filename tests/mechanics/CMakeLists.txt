set(FILOSIM_TET_TEST_HELPERS
    tet_test_cantilever.cpp
    tet_test_elements.cpp
    tet_test_meshes.cpp
    tet_test_static.cpp)

filosim_add_test_suite(mechanics
  SOURCES ${FILOSIM_TET_TEST_HELPERS}
          test_sparse_cholesky.cpp
          test_tet_body.cpp
          test_tet_cantilever.cpp
          test_tet_conditioning.cpp
          test_tet_element.cpp
          test_tet_patch.cpp
          test_tet_relaxation.cpp
          test_tet_slowest_mode.cpp
          test_tet_warped.cpp
          beam_test_support.cpp
          test_beam_cantilever.cpp
          test_beam_chain.cpp
          test_beam_element.cpp
          test_beam_section.cpp
          test_beam_settling.cpp
          test_block_tridiagonal.cpp
          test_rotation.cpp
          linear_test_component.cpp
          random_lcp.cpp
          test_compliance.cpp
          test_constraint_row.cpp
          test_contact_patch.cpp
          test_dense_cholesky.cpp
          test_for_each_component.cpp
          ${PROJECT_SOURCE_DIR}/tests/support/lcp_enumeration.cpp
          test_lcp_enumeration.cpp
          test_pgs.cpp
          test_pgs_infeasible.cpp
          test_pgs_projected_path.cpp
          test_pinned_chain.cpp
  LIBS filosim::mechanics ext::tbb)

# Fine meshes (tens of seconds).
filosim_add_test_suite(mechanics_heavy
  SOURCES ${FILOSIM_TET_TEST_HELPERS}
          test_tet_cantilever_heavy.cpp
  LIBS filosim::mechanics ext::tbb
  LABELS heavy
  TIMEOUT 900)

filosim_add_test_suite(mechanics
  SOURCES linear_test_component.cpp random_lcp.cpp
          test_constraint_row.cpp test_lcp_enumeration.cpp test_pgs.cpp test_pgs_infeasible.cpp
          test_compliance.cpp test_pinned_chain.cpp test_contact_patch.cpp
  LIBS filosim::mechanics ext::tbb)

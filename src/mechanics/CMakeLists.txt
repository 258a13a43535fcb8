filosim_add_module(mechanics
  SOURCES component.cpp
          constraint_row.cpp constraint_warm_start.cpp compliance.cpp
          lcp_problem.cpp lcp_certificate.cpp lcp_enumeration.cpp pgs.cpp pgs_subspace.cpp pgs_sweep.cpp
  PUBLIC_DEPS filosim::common filosim::geometry
  PRIVATE_DEPS ext::tbb)

filosim_add_module(mechanics
  SOURCES component.cpp
          # cell bodies: corotational tetrahedra, CHOLMOD
          material.cpp
          sparse_cholesky.cpp
          sparse_cholesky_blas.cpp
          tet_block_pattern.cpp
          tet_body.cpp
          tet_core.cpp
          tet_element.cpp
          tet_mass.cpp
          tet_rotation.cpp
          tet_slowest_mode.cpp
          tet_system_matrix.cpp
          # the warped compliance mode: rest compliance by node, free motion by PCG
          preconditioned_cg.cpp
          rest_compliance.cpp
          # filopodia: corotational Timoshenko beams, block Thomas
          beam_chain.cpp
          beam_drag.cpp
          beam_element.cpp
          beam_mass.cpp
          beam_relaxation.cpp
          beam_section.cpp
          block_tridiagonal.cpp
          rotation.cpp
          # the constraint layer: rows, compliance, projected Gauss–Seidel
          compliance.cpp
          constraint_row.cpp
          constraint_warm_start.cpp
          dense_cholesky.cpp
          lcp_certificate.cpp
          lcp_problem.cpp
          mode_damping.cpp
          pgs.cpp
          pgs_projected_path.cpp
          pgs_subspace.cpp
          pgs_sweep.cpp
  PUBLIC_DEPS filosim::common filosim::geometry filosim::scene
  # ext::openblas: it must serve CHOLMOD's BLAS calls (extern/openblas.cmake; checked by
  # SparseCholeskyBlas in tests/mechanics).
  PRIVATE_DEPS ext::cholmod ext::openblas ext::tbb ${CMAKE_DL_LIBS})

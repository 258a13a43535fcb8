# Benchmarks measure and print ratios against a baseline measured in the same run; they are not
# tests and assert nothing. Build: cmake --build build/release --target benchmarks
add_custom_target(benchmarks)
function(filosim_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} filosim_warnings)
  set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)
  add_dependencies(benchmarks ${name})
endfunction()

filosim_add_benchmark(bench_beam_chain SOURCES bench_beam_chain.cpp LIBS filosim::mechanics)
# Optics (issue 9): FFT convolution against a plain FFT of the same size, FFTW_ESTIMATE against
# FFTW_MEASURE, and the whole optics time per frame of the paper's two-cell frame.
filosim_add_benchmark(bench_optics SOURCES bench_optics.cpp LIBS filosim::render ext::fftw ext::tbb)
# Cell bodies: CHOLMOD factorisation and solve vs node count (issue 4).
filosim_add_benchmark(bench_tet_cholesky
  SOURCES bench_tet_cholesky.cpp ${PROJECT_SOURCE_DIR}/tests/mechanics/tet_test_meshes.cpp
  LIBS filosim::mechanics ext::tbb)
target_include_directories(bench_tet_cholesky PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# Cell bodies: the warped compliance and correction for rows shaped like the paper scene's.
filosim_add_benchmark(bench_compliance
  SOURCES bench_compliance.cpp ${PROJECT_SOURCE_DIR}/tests/mechanics/tet_test_meshes.cpp
  LIBS filosim::mechanics ext::tbb)
target_include_directories(bench_compliance PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# Proximity detection (issue 6): time per step against the number of primitives, 1k to 100k.
filosim_add_benchmark(bench_collision SOURCES bench_collision.cpp LIBS filosim::collision)
filosim_add_benchmark(bench_meshing SOURCES bench_meshing.cpp LIBS filosim::geometry)

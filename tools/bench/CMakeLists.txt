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

filosim_add_benchmark(bench_meshing SOURCES bench_meshing.cpp LIBS filosim::geometry)

# libFuzzer targets (FILOSIM_FUZZ=ON, clang; tools/fuzz builds and runs them): one per reader of
# files a user hands to filosim. Each is instrumented with ASan and UBSan (top-level CMakeLists).
function(filosim_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(fuzz_${name} ${ARG_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS} filosim_warnings)
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

set(random_scene ${PROJECT_SOURCE_DIR}/tests/scene/random_scene.cpp)
filosim_add_fuzzer(scene SOURCES fuzz_scene.cpp ${random_scene} LIBS filosim::scene)
target_include_directories(fuzz_scene PRIVATE ${PROJECT_SOURCE_DIR}/tests/scene)
filosim_add_fuzzer(vtu SOURCES fuzz_vtu.cpp LIBS filosim::geometry)
filosim_add_fuzzer(msh SOURCES fuzz_msh.cpp LIBS filosim::geometry)
filosim_add_fuzzer(obj SOURCES fuzz_obj.cpp LIBS filosim::collision)
filosim_add_fuzzer(stl SOURCES fuzz_stl.cpp LIBS filosim::collision)
filosim_add_fuzzer(bullet SOURCES fuzz_bullet.cpp LIBS filosim::collision)
filosim_add_fuzzer(psf SOURCES fuzz_psf.cpp LIBS filosim::io filosim::render)

# The generated seeds (a plain program: no libFuzzer main).
add_executable(fuzz_seeds fuzz_seeds.cpp ${random_scene})
target_include_directories(fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests/scene)
target_link_libraries(fuzz_seeds PRIVATE filosim::io filosim::common ext::bullet filosim_warnings)

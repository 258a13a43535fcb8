include(GoogleTest)

# Shared test helpers (finite differences, Eigen comparisons) and the paths tests need.
add_library(filosim_test_support STATIC support/ctc_checker.cpp support/elastica.cpp
                                          support/file_contents.cpp support/finite_difference.cpp
                                          support/test_paths.cpp)
target_include_directories(filosim_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(filosim_test_support PUBLIC filosim::common ext::gtest)
# Private: only test_paths.cpp sees them (support/test_paths.h says why).
target_compile_definitions(filosim_test_support PRIVATE
  FILOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FILOSIM_BINARY_DIR="${PROJECT_BINARY_DIR}"
  FILOSIM_EXECUTABLE="$<TARGET_FILE:filosim>")

# The independent interpenetration audit of exported meshes and the readers of a run's output
# folder (tests/scenes and its audit_output tool, which tools/bench/paper_runs calls).
add_library(filosim_scene_audit STATIC
  support/audit_body.cpp support/audit_geometry.cpp support/box_tree.cpp
  support/interpenetration_audit.cpp support/run_outputs.cpp support/vtk_xml_reader.cpp)
target_include_directories(filosim_scene_audit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(filosim_scene_audit PUBLIC filosim::common
                      PRIVATE filosim::io ext::nlohmann_json filosim_warnings)

# filosim_add_test_suite(<name> SOURCES ... LIBS ... [LABELS ...] [TIMEOUT s])
#
# One test executable per folder of tests/ (mirroring src/), each GoogleTest case a CTest test.
# Label "unit" by default; whole-scene runs are "scene", long ones "heavy" (tools/test runs all;
# `ctest -LE heavy` skips the long ones).
function(filosim_add_test_suite name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(test_${name} ${ARG_SOURCES})
  target_link_libraries(test_${name} PRIVATE ${ARG_LIBS} filosim_test_support ext::gtest_main
                        filosim_warnings)
  gtest_discover_tests(test_${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
endfunction()

foreach(dir IN LISTS FILOSIM_MODULES ITEMS app scenes stability install tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

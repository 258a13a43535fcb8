# The Python tools of tools/ (tools/pylib and the scripts on it), run by Debian's python3, which
# tools/setup gives numpy, matplotlib and tifffile.
find_program(FILOSIM_DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(FILOSIM_DEBIAN_PYTHON)
  add_test(NAME tools.accuracy_vs_time
           COMMAND ${FILOSIM_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_accuracy_vs_time.py
                   --source ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/accuracy_vs_time)
  set_tests_properties(tools.accuracy_vs_time PROPERTIES LABELS scene TIMEOUT 600)
endif()

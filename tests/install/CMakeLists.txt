# Installs the build into a scratch prefix and builds a tiny consumer project against it with
# find_package(filosim), then runs the consumer.
add_test(NAME install.consumer_builds_against_installed_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_build.cmake)
set_tests_properties(install.consumer_builds_against_installed_package PROPERTIES
                     LABELS install TIMEOUT 600)

# No two of our shared libraries may define the same strong symbol: the dynamic linker would
# bind every caller to whichever library loads first, silently mixing two classes of one name
# (ODR violation). Weak symbols (inline functions, templates) are allowed.
set(FILOSIM_LIBRARY_FILES "")
foreach(module IN LISTS FILOSIM_MODULES)
  if(TARGET filosim_${module})
    list(APPEND FILOSIM_LIBRARY_FILES $<TARGET_FILE:filosim_${module}>)
  endif()
endforeach()
add_test(NAME install.no_strong_symbol_in_two_libraries
         COMMAND ${CMAKE_COMMAND} "-DLIBRARIES=${FILOSIM_LIBRARY_FILES}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/unique_symbols.cmake)
set_tests_properties(install.no_strong_symbol_in_two_libraries PROPERTIES LABELS unit)

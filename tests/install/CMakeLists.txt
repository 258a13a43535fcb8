# Installs the build into a scratch prefix and builds a tiny consumer project against it with
# find_package(filosim), then runs the consumer.
add_test(NAME install.consumer_builds_against_installed_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_build.cmake)
set_tests_properties(install.consumer_builds_against_installed_package PROPERTIES
                     LABELS install TIMEOUT 600)

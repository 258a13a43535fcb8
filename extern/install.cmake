# `cmake --install` puts the libraries, the public headers, the filosim executable and a CMake
# package config under the prefix, so that another project can find_package(filosim) and link
# filosim::<module>. Only the dependencies that appear in public headers (Eigen, Bullet) are
# found again by the consumer: their recipes are installed with the config.
include(CMakePackageConfigHelpers)
set(FILOSIM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/filosim)
install(EXPORT filosimTargets NAMESPACE filosim:: DESTINATION ${FILOSIM_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/extern/filosimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/filosimConfig.cmake INSTALL_DESTINATION ${FILOSIM_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/filosimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/filosimConfig.cmake
              ${PROJECT_BINARY_DIR}/filosimConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/extern/eigen.cmake
              ${PROJECT_SOURCE_DIR}/extern/bullet.cmake
        DESTINATION ${FILOSIM_CMAKE_DIR})

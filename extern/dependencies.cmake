# Every external dependency comes from a Debian package (tools/setup installs them); nothing is
# downloaded at configure time. Each recipe defines one imported target named ext::<name>.
# Imported targets' include directories are SYSTEM includes for our code, so third-party
# headers never trip our -Werror.
find_package(PkgConfig REQUIRED)
foreach(recipe eigen bullet cholmod openblas fftw tiff boost tomlplusplus cgal tbb random123
               spdlog nlohmann_json png openssl)
  include(${CMAKE_CURRENT_LIST_DIR}/${recipe}.cmake)
endforeach()
if(FILOSIM_BUILD_TESTS)
  include(${CMAKE_CURRENT_LIST_DIR}/gtest.cmake)
endif()

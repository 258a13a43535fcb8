# Eigen 3.4 (libeigen3-dev), header only. Used in public headers.
if(NOT TARGET ext::eigen)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  add_library(ext::eigen INTERFACE IMPORTED GLOBAL)
  target_link_libraries(ext::eigen INTERFACE Eigen3::Eigen)
endif()

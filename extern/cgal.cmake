# CGAL 5.5 (libcgal-dev), header only, for tetrahedral meshing. Heavy: only one translation unit
# (src/geometry/mesh_implicit.cpp) may include it, to keep builds fast.
if(NOT TARGET ext::cgal)
  set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
  find_package(CGAL 5.5 REQUIRED)
  add_library(ext::cgal INTERFACE IMPORTED GLOBAL)
  target_link_libraries(ext::cgal INTERFACE CGAL::CGAL)
endif()

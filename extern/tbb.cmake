# oneTBB (libtbb-dev), for parallel loops over components, elements and voxels.
if(NOT TARGET ext::tbb)
  find_package(TBB REQUIRED)
  add_library(ext::tbb INTERFACE IMPORTED GLOBAL)
  target_link_libraries(ext::tbb INTERFACE TBB::tbb)
endif()

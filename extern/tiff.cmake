# libtiff (libtiff-dev).
if(NOT TARGET ext::tiff)
  find_package(TIFF REQUIRED)
  add_library(ext::tiff INTERFACE IMPORTED GLOBAL)
  target_link_libraries(ext::tiff INTERFACE TIFF::TIFF)
endif()

# libpng (libpng-dev), for previews.
if(NOT TARGET ext::png)
  find_package(PNG REQUIRED)
  add_library(ext::png INTERFACE IMPORTED GLOBAL)
  target_link_libraries(ext::png INTERFACE PNG::PNG)
endif()

# Random123 (librandom123-dev), header only: counter-based Philox streams.
if(NOT TARGET ext::random123)
  find_path(FILOSIM_RANDOM123_INCLUDE Random123/philox.h REQUIRED)
  add_library(ext::random123 INTERFACE IMPORTED GLOBAL)
  target_include_directories(ext::random123 INTERFACE ${FILOSIM_RANDOM123_INCLUDE})
endif()

# spdlog (libspdlog-dev), compiled library with its bundled fmt from Debian.
if(NOT TARGET ext::spdlog)
  find_package(spdlog REQUIRED)
  add_library(ext::spdlog INTERFACE IMPORTED GLOBAL)
  target_link_libraries(ext::spdlog INTERFACE spdlog::spdlog)
endif()

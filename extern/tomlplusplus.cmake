# toml++ 3 (libtomlplusplus-dev), header only, for the scene loader.
if(NOT TARGET ext::tomlplusplus)
  find_package(tomlplusplus 3 REQUIRED)
  add_library(ext::tomlplusplus INTERFACE IMPORTED GLOBAL)
  target_link_libraries(ext::tomlplusplus INTERFACE tomlplusplus::tomlplusplus)
endif()

filosim_add_module(io
  SOURCES atomic_file.cpp
  PUBLIC_DEPS filosim::common)

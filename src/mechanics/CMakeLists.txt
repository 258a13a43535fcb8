filosim_add_module(mechanics
  SOURCES component.cpp
  PUBLIC_DEPS filosim::common filosim::geometry)

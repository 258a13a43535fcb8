filosim_add_module(geometry
  SOURCES closest_points.cpp
  PUBLIC_DEPS filosim::common filosim::scene)

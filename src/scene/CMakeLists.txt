filosim_add_module(scene
  SOURCES scene.cpp
  PUBLIC_DEPS filosim::common)

filosim_add_module(mechanics
  SOURCES component.cpp rotation.cpp beam_section.cpp beam_element.cpp
  PUBLIC_DEPS filosim::common filosim::geometry)

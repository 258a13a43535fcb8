filosim_add_module(mechanics
  SOURCES component.cpp rotation.cpp beam_section.cpp beam_element.cpp beam_mass.cpp
          block_tridiagonal.cpp beam_chain.cpp
  PUBLIC_DEPS filosim::common filosim::geometry)

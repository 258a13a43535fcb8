filosim_add_module(io
  SOURCES atomic_file.cpp vtk_xml.cpp
  PUBLIC_DEPS filosim::common)

filosim_add_module(scene
  SOURCES loader.cpp suggest.cpp writer.cpp
          internal/checks.cpp internal/cross_check.cpp internal/sections_cells.cpp
          internal/sections_general.cpp internal/sections_imaging.cpp internal/toml_reader.cpp
  PUBLIC_DEPS filosim::common
  PRIVATE_DEPS ext::tomlplusplus)

filosim_add_module(common
  SOURCES error.cpp gradient_noise.cpp interrupt.cpp log.cpp progress.cpp random.cpp units.cpp version.cpp
  PUBLIC_DEPS ext::eigen
  PRIVATE_DEPS ext::spdlog ext::random123)
target_compile_definitions(filosim_common PRIVATE FILOSIM_VERSION="${PROJECT_VERSION}")

filosim_add_module(render
  SOURCES
    body_particle_seeding.cpp
    filopodium_particle_seeding.cpp
    particle_cloud.cpp
    phantom_grid.cpp
    phantom_renderer.cpp
    phantom_splatting.cpp
    tet_locator.cpp
    texture.cpp
    texture_density.cpp
  PUBLIC_DEPS filosim::common filosim::scene filosim::geometry
  PRIVATE_DEPS ext::tbb)

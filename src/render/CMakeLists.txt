# docs/architecture.md, "Rendering": the particle texture and its phantom; the virtual microscope
# (volumes, PSF models, FFT convolution, illumination, integration over output voxels, camera,
# SNR, the per-frame driver); the ground-truth masks.
filosim_add_module(render
  SOURCES
    body_particle_seeding.cpp
    camera.cpp
    convolution.cpp
    filopodium_particle_seeding.cpp
    illumination.cpp
    label_raster.cpp
    microscope.cpp
    particle_cloud.cpp
    phantom_grid.cpp
    phantom_renderer.cpp
    phantom_splatting.cpp
    psf.cpp
    psf_born_wolf.cpp
    psf_file.cpp
    psf_gaussian.cpp
    psf_support.cpp
    segment_voxels.cpp
    separable_blur.cpp
    separable_kernel.cpp
    snr.cpp
    texture.cpp
    texture_density.cpp
    volume.cpp
    voxel_integration.cpp
  PUBLIC_DEPS filosim::common filosim::scene filosim::geometry
  PRIVATE_DEPS ext::fftw ext::tbb)

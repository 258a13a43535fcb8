# The virtual microscope (ARCHITECTURE.md, "Rendering"): volumes, PSF models, FFT convolution,
# illumination, integration over output voxels, camera, SNR, and the per-frame driver.
filosim_add_module(render
  SOURCES
    camera.cpp
    convolution.cpp
    illumination.cpp
    microscope.cpp
    psf.cpp
    psf_born_wolf.cpp
    psf_file.cpp
    psf_gaussian.cpp
    psf_support.cpp
    snr.cpp
    volume.cpp
    voxel_integration.cpp
  PUBLIC_DEPS filosim::common filosim::scene
  PRIVATE_DEPS ext::fftw ext::tbb)

filosim_add_test_suite(render
  SOURCES
    test_camera.cpp
    test_convolution.cpp
    test_illumination.cpp
    test_microscope.cpp
    test_psf.cpp
    test_psf_file.cpp
    test_snr.cpp
    test_voxel_integration.cpp
  LIBS filosim::render filosim::io ext::tbb)

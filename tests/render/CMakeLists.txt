add_library(filosim_render_fixtures STATIC render_fixtures.cpp)
target_include_directories(filosim_render_fixtures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(filosim_render_fixtures PUBLIC filosim::geometry PRIVATE filosim_warnings)

filosim_add_test_suite(render
  SOURCES
    test_body_particles.cpp
    test_camera.cpp
    test_convolution.cpp
    test_filopodium_particles.cpp
    test_illumination.cpp
    test_label_raster.cpp
    test_microscope.cpp
    test_phantom.cpp
    test_psf.cpp
    test_psf_file.cpp
    test_segment_voxels.cpp
    test_separable_blur.cpp
    test_separable_kernel.cpp
    test_snr.cpp
    test_thin_filopodium_masks.cpp
    test_voxel_integration.cpp
  LIBS filosim::render filosim::io filosim_render_fixtures ext::tbb)

filosim_add_test_suite(render_heavy
  SOURCES test_paper_scale.cpp
  LIBS filosim::render filosim_render_fixtures ext::tbb
  LABELS heavy)

filosim_add_test_suite(io
  SOURCES test_tiff.cpp
  LIBS filosim::io)

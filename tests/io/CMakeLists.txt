filosim_add_test_suite(io
  SOURCES test_append_file.cpp test_atomic_file.cpp test_ctc_tracks.cpp test_preview.cpp test_tiff.cpp
  LIBS filosim::io)

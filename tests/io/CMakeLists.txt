filosim_add_test_suite(io
  SOURCES test_ctc_tracks.cpp test_atomic_file.cpp test_preview.cpp
  LIBS filosim::io)

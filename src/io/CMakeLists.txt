filosim_add_module(io
  SOURCES
    append_file.cpp
    atomic_file.cpp
    ctc_tracks.cpp
    png.cpp
    preview.cpp
    sha256.cpp
    tiff_handle.cpp
    tiff_reader.cpp
    tiff_writer.cpp
    vtk_xml.cpp
  PUBLIC_DEPS filosim::common
  PRIVATE_DEPS ext::openssl ext::png ext::tiff)

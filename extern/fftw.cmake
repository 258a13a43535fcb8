# FFTW3 in single precision with its threads library (libfftw3-dev).
if(NOT TARGET ext::fftw)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(FILOSIM_FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
  find_library(FILOSIM_FFTW3F_THREADS fftw3f_threads REQUIRED)
  add_library(ext::fftw INTERFACE IMPORTED GLOBAL)
  target_link_libraries(ext::fftw INTERFACE ${FILOSIM_FFTW3F_THREADS} PkgConfig::FILOSIM_FFTW3F)
endif()

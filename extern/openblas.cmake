# OpenBLAS, pthread flavour (libopenblas0-pthread, libopenblas-dev). CHOLMOD links the generic
# libblas.so.3, which Debian's alternatives may point at the reference BLAS (7x slower in a
# supernodal factorisation measured here). Linking libopenblas directly puts its BLAS symbols
# first in the global lookup scope, whatever the alternatives say; tests/mechanics checks which
# library actually serves dgemm_ at run time.
if(NOT TARGET ext::openblas)
  find_library(FILOSIM_OPENBLAS_LIBRARY openblas
               PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/openblas-pthread NO_DEFAULT_PATH)
  find_library(FILOSIM_OPENBLAS_LIBRARY openblas REQUIRED)
  add_library(ext::openblas INTERFACE IMPORTED GLOBAL)
  target_link_libraries(ext::openblas INTERFACE ${FILOSIM_OPENBLAS_LIBRARY})
  target_link_options(ext::openblas INTERFACE -Wl,--no-as-needed ${FILOSIM_OPENBLAS_LIBRARY} -Wl,--as-needed)
endif()

# SuiteSparse CHOLMOD (libsuitesparse-dev). Its BLAS must be OpenBLAS: see openblas.cmake.
if(NOT TARGET ext::cholmod)
  find_path(FILOSIM_CHOLMOD_INCLUDE cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
  find_library(FILOSIM_CHOLMOD_LIBRARY cholmod REQUIRED)
  find_library(FILOSIM_SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
  add_library(ext::cholmod INTERFACE IMPORTED GLOBAL)
  target_include_directories(ext::cholmod INTERFACE ${FILOSIM_CHOLMOD_INCLUDE})
  target_link_libraries(ext::cholmod INTERFACE ${FILOSIM_CHOLMOD_LIBRARY}
                        ${FILOSIM_SUITESPARSECONFIG_LIBRARY})
endif()

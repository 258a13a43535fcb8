cmake_minimum_required(VERSION 3.25)
project(filosim VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Synthetic 3D time-lapse microscopy of interacting motile cells with filopodia")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Shared libraries keep our private dependencies (CGAL, CHOLMOD, FFTW, ...) out of the link
# interface of the installed package: a consumer of find_package(filosim) needs only Eigen and
# Bullet, which appear in public headers.
option(BUILD_SHARED_LIBS "Build filosim's libraries as shared objects" ON)
option(FILOSIM_BUILD_TESTS "Build the test suite" ON)
option(FILOSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FILOSIM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; see tools/fuzz)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(GNUInstallDirs)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# Installed binaries find the installed libraries; build-tree binaries keep their build RPATH.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/extern)
include(extern/dependencies.cmake)
include(extern/filosim_target.cmake)

# Warnings as errors on our own code only (third-party headers are SYSTEM includes).
# -Wrestrict is off: GCC 12 reports false positives inside std::string at -O3 (GCC PR 105329).
# The fuzz build (clang) reports warnings without failing: GCC's verdict is the one CI keeps.
add_library(filosim_warnings INTERFACE)
target_compile_options(filosim_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wno-unused-parameter>
  $<$<AND:$<COMPILE_LANGUAGE:CXX>,$<NOT:$<BOOL:${FILOSIM_FUZZ}>>>:-Werror>
  $<$<AND:$<COMPILE_LANGUAGE:CXX>,$<CXX_COMPILER_ID:GNU>>:-Wno-restrict>)
# Undefined behaviour aborts (-fno-sanitize-recover) instead of printing and going on, so that a
# test or fuzz run that hits it fails.
if(FILOSIM_SANITIZE OR FILOSIM_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FILOSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FILOSIM_FUZZ needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation for libFuzzer in every library; only the fuzz targets link its main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The modules, in dependency order (docs/architecture.md, "Modules"): nothing reaches upward.
set(FILOSIM_MODULES common scene geometry mechanics collision sim rigid render io pipeline)
foreach(module IN LISTS FILOSIM_MODULES)
  add_subdirectory(src/${module})
endforeach()
add_subdirectory(src/app)
add_subdirectory(tools/bench)

if(FILOSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FILOSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(extern/install.cmake)

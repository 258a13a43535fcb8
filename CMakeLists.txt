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

# The instruction set the code is compiled for. "default": the compiler's default (binaries that
# run on any x86-64, and the same meshes from one such build to the next); "auto":
# x86-64-v3 (AVX2, FMA; Haswell and Zen on) when the compiler can target it and the CPU building
# it has it, the default otherwise; anything else is passed on as -march=. x86-64-v3 takes
# 0.90–0.97 of the mechanics' time of the default on the paper's two-cell scene, 0.94 on its
# compressed cut (docs/performance.md), but its rounding (FMA, wider packets) reaches the
# meshing: the same scene gets meshes a few nodes apart (1371 against 1372 nodes), so its
# datasets are not the default build's. run.json's provenance says which instruction set made a
# run.
set(FILOSIM_ARCH "default" CACHE STRING "Target instruction set: default, auto or a -march= value")
set(FILOSIM_MARCH "")
if(FILOSIM_ARCH STREQUAL "auto")
  include(CheckCXXCompilerFlag)
  include(CheckCXXSourceRuns)
  check_cxx_compiler_flag(-march=x86-64-v3 FILOSIM_COMPILER_HAS_X86_64_V3)
  if(FILOSIM_COMPILER_HAS_X86_64_V3 AND NOT CMAKE_CROSSCOMPILING)
    # Compiled for the default target, so that it runs, and answers, on any x86-64 CPU.
    check_cxx_source_runs([[
      int main() {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                       __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("f16c")
                   ? 0 : 1;
      }]] FILOSIM_HOST_HAS_X86_64_V3)
    if(FILOSIM_HOST_HAS_X86_64_V3)
      set(FILOSIM_MARCH x86-64-v3)
    endif()
  endif()
elseif(NOT FILOSIM_ARCH STREQUAL "default" AND NOT FILOSIM_ARCH STREQUAL "")
  set(FILOSIM_MARCH ${FILOSIM_ARCH})
endif()
if(FILOSIM_MARCH)
  add_compile_options(-march=${FILOSIM_MARCH})
  message(STATUS "filosim: compiled for -march=${FILOSIM_MARCH} (FILOSIM_ARCH=${FILOSIM_ARCH})")
else()
  message(STATUS "filosim: compiled for the compiler's default target (FILOSIM_ARCH=${FILOSIM_ARCH})")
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
# With -march set, GCC 12 also reports -Warray-bounds inside Eigen's AVX loads of fixed-size
# vectors (beam_kinematics.h) and -Wstringop-overflow in std::reverse over a fixed byte buffer
# (vtu_reader.cpp), both in code whose bounds are checked: off for such builds.
# The fuzz build (clang) reports warnings without failing: GCC's verdict is the one CI keeps.
add_library(filosim_warnings INTERFACE)
target_compile_options(filosim_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wno-unused-parameter>
  $<$<AND:$<COMPILE_LANGUAGE:CXX>,$<NOT:$<BOOL:${FILOSIM_FUZZ}>>>:-Werror>
  $<$<AND:$<COMPILE_LANGUAGE:CXX>,$<CXX_COMPILER_ID:GNU>>:-Wno-restrict>
  $<$<AND:$<COMPILE_LANGUAGE:CXX>,$<CXX_COMPILER_ID:GNU>,$<BOOL:${FILOSIM_MARCH}>>:-Wno-array-bounds>
  $<$<AND:$<COMPILE_LANGUAGE:CXX>,$<CXX_COMPILER_ID:GNU>,$<BOOL:${FILOSIM_MARCH}>>:-Wno-stringop-overflow>)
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

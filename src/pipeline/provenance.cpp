#include "pipeline/provenance.h"

#include <LinearMath/btScalar.h>
#include <cholmod.h>
#include <fftw3.h>
#include <tiffio.h>

#include <Eigen/Core>
#include <fstream>

extern "C" char* openblas_get_config(void);

namespace filosim {
namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown";
}

// The vector instructions this build was compiled for (CMake's FILOSIM_ARCH): builds for
// x86-64 and for x86-64-v3 give results that differ in their last bits.
std::string instruction_set() {
#if defined(__AVX512F__)
  return "AVX-512F, AVX2, FMA";
#elif defined(__AVX2__) && defined(__FMA__)
  return "AVX2, FMA";
#elif defined(__AVX__)
  return "AVX";
#else
  return "SSE2";
#endif
}

std::string first_line(const char* text) {
  const std::string s(text);
  return s.substr(0, s.find('\n'));
}

}  // namespace

std::vector<std::pair<std::string, std::string>> provenance() {
  const int bullet = btGetVersion();
  return {
      {"compiler", std::string("GCC ") + __VERSION__},
      {"bullet", std::to_string(bullet / 100) + "." + std::to_string(bullet % 100) +
                     (sizeof(btScalar) == 8 ? " (double precision)" : " (single precision)")},
      {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                    "." + std::to_string(EIGEN_MINOR_VERSION)},
      {"cholmod", std::to_string(CHOLMOD_MAIN_VERSION) + "." + std::to_string(CHOLMOD_SUB_VERSION) +
                      "." + std::to_string(CHOLMOD_SUBSUB_VERSION)},
      {"blas", std::string("OpenBLAS ") + openblas_get_config()},
      {"fftw", fftwf_version},
      {"libtiff", first_line(TIFFGetVersion())},
      {"cpu", cpu_model()},
      {"instruction_set", instruction_set()},
  };
}

}  // namespace filosim

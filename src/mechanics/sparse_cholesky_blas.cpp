#include "mechanics/sparse_cholesky_blas.h"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <system_error>

extern "C" {
void openblas_set_num_threads(int num_threads);
int openblas_get_num_threads(void);
}

namespace filosim {

void use_single_threaded_blas() {
  static std::once_flag once;
  std::call_once(once, [] { openblas_set_num_threads(1); });
}

void serialize_openmp_regions_in_this_thread() {
  // Looked up rather than linked: CHOLMOD brings libgomp, and filosim itself uses no OpenMP.
  using SetLevels = void (*)(int);
  static const auto set_max_active_levels =
      reinterpret_cast<SetLevels>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels"));
  if (set_max_active_levels != nullptr) set_max_active_levels(0);
}

std::string blas_library_path() {
  // RTLD_DEFAULT searches the global scope in load order, the same lookup the dynamic linker
  // uses to bind libcholmod's undefined dgemm_.
  void* symbol = dlsym(RTLD_DEFAULT, "dgemm_");
  Dl_info info{};
  if (symbol == nullptr || dladdr(symbol, &info) == 0 || info.dli_fname == nullptr) return {};
  // Resolved, because Debian's libblas.so.3 is an alternatives link to whichever BLAS.
  std::error_code error;
  const std::filesystem::path resolved = std::filesystem::canonical(info.dli_fname, error);
  return error ? std::string(info.dli_fname) : resolved.string();
}

int blas_thread_count() { return openblas_get_num_threads(); }

}  // namespace filosim

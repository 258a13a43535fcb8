#pragma once
// The BLAS under CHOLMOD's supernodal factorisation. It must be OpenBLAS (ext::openblas links it
// first; Debian's generic libblas.so.3 may be the reference BLAS, several times slower) and it
// must run single-threaded: filosim parallelises over components and elements itself, and
// results must not depend on the thread count (ARCHITECTURE.md, "Speed by design").
#include <string>

namespace filosim {

/// Sets OpenBLAS to one thread, once per process (SparseCholesky calls it; idempotent).
void use_single_threaded_blas();

/// The shared object that serves dgemm_ in the global symbol scope, i.e. the one CHOLMOD's
/// calls bind to (for run reports and the OpenBLAS test); empty if none is found.
std::string blas_library_path();

/// OpenBLAS's current thread count.
int blas_thread_count();

}  // namespace filosim

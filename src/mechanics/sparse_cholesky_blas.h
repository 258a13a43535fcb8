#pragma once
// The threading of what runs under CHOLMOD. Its BLAS must be OpenBLAS (ext::openblas links it
// first; Debian's generic libblas.so.3 may be the reference BLAS, several times slower) and it
// must run single-threaded: filosim parallelises over components and elements itself, and
// results must not depend on the thread count (docs/architecture.md, "Speed by design"). Debian's
// CHOLMOD also opens OpenMP regions of 4 threads (a compile-time num_threads clause) inside the
// supernodal factorisation, one team per calling thread: measured here, they cost 2–2.5× the
// CPU time of a serial factorisation, and under our TBB workers they would oversubscribe.
#include <string>

namespace filosim {

/// Sets OpenBLAS to one thread, once per process (SparseCholesky calls it; idempotent).
void use_single_threaded_blas();

/// Makes OpenMP regions entered from the calling thread run on that thread alone (OpenMP's
/// max-active-levels is a per-thread setting, so SparseCholesky calls this before each CHOLMOD
/// call). A no-op when no OpenMP runtime is loaded.
void serialize_openmp_regions_in_this_thread();

/// The shared object that serves dgemm_ in the global symbol scope, i.e. the one CHOLMOD's
/// calls bind to (for run reports and the OpenBLAS test); empty if none is found.
std::string blas_library_path();

/// OpenBLAS's current thread count.
int blas_thread_count();

}  // namespace filosim

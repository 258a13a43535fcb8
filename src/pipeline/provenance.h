#pragma once
// What produced a run (run.json "provenance"): compiler, library versions, CPU.
#include <string>
#include <utility>
#include <vector>

namespace filosim {

/// Ordered (name, value) pairs: compiler, bullet, eigen, cholmod, blas, fftw, libtiff, cpu.
std::vector<std::pair<std::string, std::string>> provenance();

}  // namespace filosim

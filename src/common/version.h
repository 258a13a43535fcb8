#pragma once
#include <string_view>

namespace filosim {

/// filosim's version, "major.minor.patch" (from the CMake project).
std::string_view version();

}  // namespace filosim

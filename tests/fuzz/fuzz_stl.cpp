// libFuzzer target: ASCII and binary STL obstacle surfaces (collision/mesh_file.cpp).
#include <sstream>

#include "collision/mesh_file.h"
#include "common/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    filosim::read_stl(in, "fuzz.stl");
  } catch (const filosim::InputError&) {
  }
  return 0;
}

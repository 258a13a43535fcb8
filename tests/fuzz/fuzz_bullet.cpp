// libFuzzer target: .bullet obstacle files (collision/bullet_file.cpp, Bullet's world importer).
#include "collision/bullet_file.h"
#include "common/error.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    filosim::BulletFile file(filosim::fuzz::input_file(data, size, ".bullet").string());
  } catch (const filosim::InputError&) {
  }
  return 0;
}

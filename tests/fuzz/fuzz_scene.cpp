// libFuzzer target: the scene loader on arbitrary text. Every scene it accepts must also survive
// the resolved-scene round trip (written, loaded back, the same Scene), which makes the writer
// part of the target too.
#include <cstdlib>
#include <iostream>
#include <string_view>

#include "common/error.h"
#include "random_scene.h"
#include "scene/loader.h"
#include "scene/writer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The files the seed scenes name exist here (empty: the loader only checks that they do).
  static const auto base = filosim::test::write_random_scene_files();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  filosim::Scene scene;
  try {
    scene = filosim::parse_scene(text, "fuzz.toml", base);
  } catch (const filosim::InputError&) {
    return 0;  // rejected with a message: what the loader should do
  }
  const std::string resolved = filosim::write_resolved_scene(scene);
  try {
    if (filosim::parse_scene(resolved, "scene.resolved.toml", base) == scene) return 0;
    std::cerr << "the resolved scene loads back as a different Scene:\n" << resolved;
  } catch (const filosim::InputError& e) {
    std::cerr << "the resolved scene does not load: " << e.what() << "\n" << resolved;
  }
  std::abort();
}

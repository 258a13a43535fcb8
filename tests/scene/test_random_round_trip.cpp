// The resolved-scene round trip as a property: for a few hundred random valid scenes (names with
// control characters and non-ASCII text, every optional key present or absent, values across
// their ranges and units), the resolved text loads back to the same Scene and is a fixed point.
#include <gtest/gtest.h>

#include <algorithm>

#include "random_scene.h"
#include "scene/loader.h"
#include "scene/writer.h"

namespace filosim {
namespace {

constexpr int kScenes = 400;

bool has_control_character(const std::string& s) {
  return std::any_of(s.begin(), s.end(), [](char c) { return c < 0x20 || c == 0x7F; });
}
bool has_non_ascii(const std::string& s) {
  return std::any_of(s.begin(), s.end(),
                     [](char c) { return static_cast<unsigned char>(c) >= 0x80; });
}

/// Which parts of two scenes differ, for the failure message.
std::string differences(const Scene& a, const Scene& b) {
  std::string out;
  const auto part = [&](bool same, const std::string& name) {
    if (!same) out += " " + name;
  };
  part(a.info == b.info, "scene");
  part(a.effects == b.effects, "effects");
  part(a.solver == b.solver, "solver");
  part(a.medium == b.medium, "medium");
  part(a.materials == b.materials, "materials");
  part(a.cells.size() == b.cells.size(), "cell count");
  for (std::size_t i = 0; i < std::min(a.cells.size(), b.cells.size()); ++i) {
    const CellSpec &x = a.cells[i], &y = b.cells[i];
    const std::string c = "cell[" + std::to_string(i) + "].";
    part(x.name == y.name && x.label == y.label && x.material == y.material, c + "name");
    part(x.body == y.body, c + "body");
    part(x.filopodia == y.filopodia, c + "filopodia");
    part(x.explicit_filopodia == y.explicit_filopodia, c + "filopodium");
    part(x.trajectory == y.trajectory, c + "trajectory");
  }
  part(a.obstacles == b.obstacles, "obstacles");
  part(a.texture == b.texture, "texture");
  part(a.microscope == b.microscope, "microscope");
  part(a.output == b.output, "output");
  return out;
}

TEST(SceneRandomRoundTrip, ResolvedScenesLoadBackUnchanged) {
  const auto dir = test::write_random_scene_files();
  int control = 0, non_ascii = 0, cells = 0, obstacles = 0;
  for (int seed = 0; seed < kScenes; ++seed) {
    const std::string text = test::random_scene_text(seed);
    Scene original;
    try {
      original = parse_scene(text, "random.toml", dir);
    } catch (const std::exception& e) {
      FAIL() << "random scene " << seed << " does not load:\n" << e.what() << "\n" << text;
    }
    const std::string resolved = write_resolved_scene(original);
    Scene again;
    try {
      again = parse_scene(resolved, "scene.resolved.toml", dir);
    } catch (const std::exception& e) {
      FAIL() << "the resolved scene of random scene " << seed << " does not load:\n"
             << e.what() << "\n"
             << resolved;
    }
    ASSERT_TRUE(again == original)
        << "random scene " << seed << " differs in" << differences(original, again) << ":\n"
        << text << "\nresolved:\n"
        << resolved;
    ASSERT_EQ(write_resolved_scene(again), resolved) << "random scene " << seed;

    std::string names = original.info.name;
    for (const auto& [name, m] : original.materials) names += name;
    for (const CellSpec& c : original.cells) names += c.name;
    control += has_control_character(names);
    non_ascii += has_non_ascii(names);
    cells += static_cast<int>(original.cells.size());
    obstacles += static_cast<int>(original.obstacles.size());
  }
  // The property is only as strong as what the scenes hold.
  EXPECT_GT(control, kScenes / 2);
  EXPECT_GT(non_ascii, kScenes / 2);
  EXPECT_GT(cells, kScenes);
  EXPECT_GT(obstacles, kScenes);
}

TEST(SceneRandomRoundTrip, SameSeedSameScene) {
  EXPECT_EQ(test::random_scene_text(7), test::random_scene_text(7));
  EXPECT_NE(test::random_scene_text(7), test::random_scene_text(8));
}

}  // namespace
}  // namespace filosim

// `filosim validate` prints the resolved scene; loading that text gives an identical Scene.
#include <gtest/gtest.h>

#include "every_key.h"
#include "scene/loader.h"
#include "scene/writer.h"
#include "support/test_paths.h"

namespace filosim {
namespace {

void expect_round_trip(const Scene& original, const std::filesystem::path& base) {
  const std::string text = write_resolved_scene(original);
  const Scene again = parse_scene(text, "resolved.toml", base);
  EXPECT_TRUE(again == original) << text;
  // And the resolved text is a fixed point.
  EXPECT_EQ(write_resolved_scene(again), text);
}

TEST(SceneRoundTrip, PaperScenes) {
  for (const char* name : {"two_cells", "three_cells"}) {
    const Scene s =
        load_scene(std::string(::filosim::test::source_dir()) + "/scenes/paper/" + name + ".toml");
    expect_round_trip(s, ".");
  }
}

TEST(SceneRoundTrip, EveryKey) {
  const auto dir = test::write_every_key_files();
  const Scene s = parse_scene(test::kEveryKey, "every_key.toml", dir);
  ASSERT_EQ(s.cells.size(), 2u);
  EXPECT_EQ(s.cells[0].explicit_filopodia.size(), 1u);
  EXPECT_EQ(s.obstacles.size(), 4u);
  expect_round_trip(s, dir);
}

// Issue 21: a name with a newline was written raw, and the resolved scene did not load back
// ("unescaped control characters").
TEST(SceneRoundTrip, NamesWithControlCharacters) {
  const auto dir = test::write_every_key_files();
  std::string text = test::kEveryKey;
  const auto replace = [&](const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
  };
  replace(R"(name = "every key")", R"(name = "two\nlines\t\u0000\u007F \"q\" \\ \u00b5m")");
  replace(R"(name = "first")", R"(name = "\u001b[1mbold\r")");
  const Scene s = parse_scene(text, "every_key.toml", dir);
  using namespace std::string_literals;  // the name holds a NUL
  EXPECT_EQ(s.info.name, "two\nlines\t\0\x7F \"q\" \\ \u00b5m"s);
  EXPECT_EQ(s.cells[0].name, "\x1b[1mbold\r");
  expect_round_trip(s, dir);
}

TEST(SceneRoundTrip, InequalityIsDetected) {
  const auto dir = test::write_every_key_files();
  Scene a = parse_scene(test::kEveryKey, "every_key.toml", dir);
  Scene b = a;
  b.cells[0].filopodia.tip_force.period_frames.max += 1;
  EXPECT_FALSE(a == b);
}

}  // namespace
}  // namespace filosim

#pragma once
// Running a small scene in this process and reading what it wrote.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "io/tiff.h"
#include "scene/scene.h"
#include "small_scene.h"

namespace filosim::test {

struct FinishedRun {
  std::filesystem::path scene_file;
  std::filesystem::path out;
  Scene scene;
};

/// Writes `toml` into a fresh folder `name`, loads it and runs it into `name`/out.
FinishedRun run_scene_text(const std::string& name, const std::string& toml,
                           std::optional<int> threads = std::nullopt);

/// The same for a SmallScene.
FinishedRun run_small_scene(const std::string& name, const SmallScene& scene,
                            std::optional<int> threads = std::nullopt);

nlohmann::json read_json(const std::filesystem::path& p);
std::string read_text(const std::filesystem::path& p);

/// The comma-separated rows of a CSV file, header first.
std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& p);

/// The non-zero values of a label stack.
std::set<int> labels_in(const TiffStack& stack);

/// OUT/<sequence>_GT/<kind>/<prefix><NNN>.tif for each frame, read back.
std::vector<TiffStack> read_masks(const FinishedRun& run, const std::string& kind,
                                  const std::string& prefix);

}  // namespace filosim::test

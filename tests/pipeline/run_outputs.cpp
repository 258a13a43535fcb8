#include "run_outputs.h"

#include <fstream>
#include <sstream>

#include "pipeline/pipeline.h"
#include "scene/loader.h"
#include "support/file_contents.h"

namespace filosim::test {

FinishedRun run_small_scene(const std::string& name, const SmallScene& s,
                            std::optional<int> threads) {
  return run_scene_text(name, s.toml(), threads);
}

FinishedRun run_scene_text(const std::string& name, const std::string& toml,
                           std::optional<int> threads) {
  FinishedRun run;
  const auto dir = fresh_folder(name);
  run.scene_file = write_text(dir, "scene.toml", toml);
  run.out = dir / "out";
  run.scene = load_scene(run.scene_file);
  RunOptions options;
  options.output_folder = run.out;
  options.threads = threads;
  run_pipeline(run.scene, options);
  return run;
}

std::string read_text(const std::filesystem::path& p) { return file_contents(p); }

nlohmann::json read_json(const std::filesystem::path& p) {
  return nlohmann::json::parse(read_text(p));
}

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_text(p));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::istringstream l(line);
    std::string f;
    while (std::getline(l, f, ',')) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(fields);
  }
  return rows;
}

std::set<int> labels_in(const TiffStack& stack) {
  std::set<int> labels;
  for (float v : stack.values) {
    if (v != 0.0f) labels.insert(static_cast<int>(v));
  }
  return labels;
}

std::vector<TiffStack> read_masks(const FinishedRun& run, const std::string& kind,
                                  const std::string& prefix) {
  std::vector<TiffStack> masks;
  const auto folder = run.out / (run.scene.output.sequence + "_GT") / kind;
  const int frames = run.scene.info.frames;
  for (int f = 0; f < frames; ++f) {
    char n[16];
    std::snprintf(n, sizeof n, frames > 1000 ? "%04d" : "%03d", f);
    masks.push_back(read_tiff_stack(folder / (prefix + n + ".tif")));
  }
  return masks;
}

}  // namespace filosim::test

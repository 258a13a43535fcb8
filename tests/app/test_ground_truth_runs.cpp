// The ground truth of an example scene as a user gets it: every filopodium of every frame has
// voxels in 01_GT/FIL, all of them in its cell's mask. scenes/examples/one_cell.toml's
// filopodia (radius 0.15 um, voxel 0.25 x 0.25 x 0.5 um) are thinner than half a voxel in z,
// and the centre rule alone left two of them without a voxel in frame 0 (issue 22).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "io/tiff.h"
#include "pipeline/small_scene.h"
#include "process.h"
#include "support/test_paths.h"

namespace filosim::test {
namespace {

namespace fs = std::filesystem;

TEST(GroundTruthRun, EveryFilopodiumOfTheOneCellExampleHasVoxelsInItsCellsMask) {
  const fs::path out = fresh_folder("ground-truth-one-cell") / "out";
  const fs::path scene =
      fs::path(::filosim::test::source_dir()) / "scenes" / "examples" / "one_cell.toml";
  const ProcessResult r = run_filosim({"run", scene.string(), "-o", out.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path gt = out / "01_GT";
  std::ifstream json_file(gt / "FIL" / "filopodia.json");
  const nlohmann::json filopodia = nlohmann::json::parse(json_file)["filopodia"];
  ASSERT_EQ(filopodia.size(), 3u);
  const int frames = static_cast<int>(filopodia[0]["frames"].size());
  ASSERT_GE(frames, 1);
  for (int f = 0; f < frames; ++f) {
    std::string n = std::to_string(f);  // three digits below 1000 frames
    n.insert(0, 3 - n.size(), '0');
    const TiffStack fil = read_tiff_stack(gt / "FIL" / ("fil" + n + ".tif"));
    const TiffStack seg = read_tiff_stack(gt / "SEG" / ("man_seg" + n + ".tif"));
    ASSERT_EQ(fil.values.size(), seg.values.size());
    std::map<int, long> voxels;
    for (std::size_t v = 0; v < fil.values.size(); ++v) {
      const int label = static_cast<int>(fil.values[v]);
      if (label == 0) continue;
      ++voxels[label];
      const int cell = filopodia[static_cast<std::size_t>(label - 1)]["cell"];
      EXPECT_EQ(static_cast<int>(seg.values[v]), cell) << "frame " << f << ", filopodium " << label;
    }
    for (const nlohmann::json& fp : filopodia) {
      const int label = fp["label"];
      EXPECT_GT(voxels[label], 0) << "frame " << f << ": filopodium " << label << " has no voxel";
    }
  }
}

}  // namespace
}  // namespace filosim::test

// Ground truth over whole runs: frame numbering, tracks of a cell that leaves the imaged
// volume and comes back (Cell Tracking Challenge rules), filopodium masks inside their cells.
#include <gtest/gtest.h>

#include "pipeline/pipeline.h"
#include "run_outputs.h"
#include "scene/loader.h"
#include "support/ctc_checker.h"
#include "support/test_paths.h"

namespace filosim::test {
namespace {

namespace fs = std::filesystem;

TEST(FrameNumbers, FourDigitsAboveAThousandFrames) {
  SmallScene s;
  s.mechanics = false;
  s.texture = false;
  s.images = false;
  s.previews = false;
  s.frames = 1001;
  const FinishedRun run = run_small_scene("frames-1001", s);
  const fs::path gt = run.out / "01_GT";
  for (const char* name : {"SEG/man_seg0000.tif", "SEG/man_seg1000.tif", "TRA/man_track0999.tif",
                           "TRA/man_track1000.tif", "FIL/fil0000.tif", "FIL/fil1000.tif"}) {
    EXPECT_TRUE(fs::exists(gt / name)) << name;
  }
  for (const char* name : {"SEG/man_seg000.tif", "SEG/man_seg1001.tif", "FIL/fil100.tif"}) {
    EXPECT_FALSE(fs::exists(gt / name)) << name;
  }
  EXPECT_EQ(read_text(gt / "TRA" / "man_track.txt"), "1 0 1000 0\n");
}

TEST(FrameNumbers, ThreeDigitsUpToAThousandFrames) {
  SmallScene s;
  s.mechanics = false;
  s.images = false;
  s.texture = false;
  s.previews = false;
  s.filopodia = 0;
  s.frames = 1000;
  const FinishedRun run = run_small_scene("frames-1000", s);
  EXPECT_TRUE(fs::exists(run.out / "01_GT" / "SEG" / "man_seg999.tif"));
  EXPECT_FALSE(fs::exists(run.out / "01_GT" / "SEG" / "man_seg0999.tif"));
}

// scenes/examples/leaving_cell.toml: the cell is out of view in frames 3–5 (core at x = 17 µm,
// the view ends at x = 10 µm), 1 µm into the view in frames 2 and 6.
TEST(Tracks, ACellThatLeavesAndComesBackContinuesUnderANewLabelWithItsParent) {
  FinishedRun run;
  run.scene_file =
      std::string(::filosim::test::source_dir()) + "/scenes/examples/leaving_cell.toml";
  run.out = fresh_folder("leaving-cell") / "out";
  run.scene = load_scene(run.scene_file);
  RunOptions options;
  options.output_folder = run.out;
  run_pipeline(run.scene, options);

  const std::vector<TiffStack> masks = read_masks(run, "TRA", "man_track");
  std::vector<std::set<int>> present;
  for (const TiffStack& m : masks) present.push_back(labels_in(m));
  const std::string text = read_text(run.out / "01_GT" / "TRA" / "man_track.txt");
  EXPECT_TRUE(ctc_consistent(text, present)) << text;
  EXPECT_EQ(text, "1 0 2 0\n2 6 8 1\n");
  // man_seg carries the track labels too, and tracks.csv keeps the cell's own label.
  const std::vector<TiffStack> seg = read_masks(run, "SEG", "man_seg");
  for (std::size_t f = 0; f < seg.size(); ++f) {
    EXPECT_EQ(seg[f].values, masks[f].values) << "frame " << f;
  }
  const auto rows = read_csv(run.out / "tracks.csv");
  ASSERT_EQ(rows.size(), 10u);
  for (std::size_t r = 1; r < rows.size(); ++r) EXPECT_EQ(rows[r][1], "1");
  // While away the core is where the trajectory says: x = 17 µm (rows[5] is frame 4).
  EXPECT_EQ(rows[5][0], "4");
  EXPECT_NEAR(std::stod(rows[5][2]), 17.0, 1e-9);
}

// Two cells; the view is x in [0, 10] µm. Cell 1 stays in view. Cell 2 starts out of view
// (core at x = 17 µm), comes in (frames 2–4, core at x = 11 and 8 µm), leaves (frames 5–7),
// and comes back in frame 8: its first track starts late with no parent, its second has the
// first as parent.
const char* kEnteringCell = R"(format = 1
[scene]
seed = 6
frames = 9
steps_per_frame = 30
domain = { min = ["0 um", "0 um", "0 um"], max = ["30 um", "10 um", "8 um"] }
[effects]
filopodia = false
texture = false
[materials.body]
young = "10 kPa"
poisson = 0.45
rayleigh_mass = "0.1 1/s"
rayleigh_stiffness = "0.1 s"
[[cell]]
material = "body"
body = { center = ["3 um", "5 um", "4 um"], radius = "2 um", mesh_size = "1 um" }
trajectory = { waypoints = [ { frame = 8, position = ["3 um", "5 um", "4 um"] } ] }
[[cell]]
material = "body"
body = { center = ["17 um", "5 um", "4 um"], radius = "2 um", mesh_size = "1 um" }
trajectory = { max_shift_per_step = "0.2 um", waypoints = [
  { frame = 3, position = ["8 um", "5 um", "4 um"] },
  { frame = 4, position = ["8 um", "5 um", "4 um"] },
  { frame = 6, position = ["17 um", "5 um", "4 um"] },
  { frame = 8, position = ["11 um", "5 um", "4 um"] } ] }
[microscope]
voxel_size = ["0.5 um", "0.5 um", "1 um"]
size = [20, 20, 8]
)";

TEST(Tracks, ACellThatEntersLateStartsWithoutParentAndAReturnGetsTheNextLabel) {
  const FinishedRun run = run_scene_text("entering-cell", kEnteringCell);
  const std::vector<TiffStack> masks = read_masks(run, "TRA", "man_track");
  std::vector<std::set<int>> present;
  for (const TiffStack& m : masks) present.push_back(labels_in(m));
  const std::string text = read_text(run.out / "01_GT" / "TRA" / "man_track.txt");
  EXPECT_TRUE(ctc_consistent(text, present)) << text;
  EXPECT_EQ(text, "1 0 8 0\n2 2 4 0\n3 8 8 2\n");
  EXPECT_EQ(present[0], std::set<int>{1});
  EXPECT_EQ(present[3], (std::set<int>{1, 2}));
  EXPECT_EQ(present[8], (std::set<int>{1, 3}));
}

}  // namespace
}  // namespace filosim::test

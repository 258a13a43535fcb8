// The outputs read back by Python's tifffile (Debian's python3-tifffile, run by the system
// Python: the pyenv python3 first on PATH lacks it), a reader that shares no code with ours.
// check_outputs.py states what it checks.
#include <gtest/gtest.h>

#include <cstdlib>

#include "run_outputs.h"

namespace filosim::test {
namespace {

void check_with_tifffile(const FinishedRun& run, int filopodia) {
  const Scene& s = run.scene;
  const nlohmann::json expect = {{"sequence", s.output.sequence},
                                 {"frames", s.info.frames},
                                 {"size_xyz", {kSizeX, kSizeY, kSizeZ}},
                                 {"voxel_um", {kVoxelXY, kVoxelXY, kVoxelZ}},
                                 {"frame_interval_s", s.info.frame_interval_s},
                                 {"bit_depth", s.microscope.camera.bit_depth},
                                 {"cells", s.cells.size()},
                                 {"filopodia", filopodia},
                                 {"images", s.output.images}};
  const std::string command = std::string(FILOSIM_SYSTEM_PYTHON) + " " FILOSIM_OUTPUT_CHECKER " '" +
                              run.out.string() + "' '" + expect.dump() + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  EXPECT_EQ(status, 0) << command << "\n" << output;
}

TEST(IndependentReader, TwoCellsWithFilopodiaAndEveryOpticalEffect) {
  SmallScene s;
  s.cells = 2;
  s.collisions = R"(["body-body", "body-filopodium", "filopodium-filopodium", "self"])";
  s.optics = R"(["blur", "illumination", "background", "shot-noise", "dark-current",
                 "readout-noise"])";
  check_with_tifffile(run_small_scene("tifffile-two-cells", s), 4);
}

TEST(IndependentReader, EightBitFramesAndAnotherSequence) {
  SmallScene s;
  s.bit_depth = 8;
  s.sequence = "07";
  s.optics = R"(["background", "shot-noise"])";
  const FinishedRun run = run_small_scene("tifffile-uint8", s);
  EXPECT_FALSE(std::filesystem::exists(run.out / "01"));
  EXPECT_FALSE(std::filesystem::exists(run.out / "01_GT"));
  EXPECT_EQ(read_tiff_stack(run.out / "07" / "t000.tif").bits_per_sample, 8);
  check_with_tifffile(run, 2);
}

}  // namespace
}  // namespace filosim::test

// Output folders that cannot be written: OUT is a file, OUT is read-only, the disk fills up
// during the run. Each is an I/O failure (exit code 1) with a message naming the path, never a
// crash or a truncated file, and what was written before stays intact (docs/outputs.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "io/tiff.h"
#include "pipeline/small_scene.h"
#include "process.h"
#include "support/file_contents.h"

namespace filosim::test {
namespace {

namespace fs = std::filesystem;

// Every file under `folder` with its contents.
std::map<std::string, std::string> contents(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(folder)) {
    if (e.is_regular_file())
      files[fs::relative(e.path(), folder).string()] = file_contents(e.path());
  }
  return files;
}

fs::path small_scene(const fs::path& dir) {
  return write_text(dir, "scene.toml", SmallScene{}.toml());
}

TEST(OutputFailure, OutIsAFile) {
  const fs::path dir = fresh_folder("failure-file");
  const fs::path out = write_text(dir, "out", "a file, not a folder");
  const ProcessResult r = run_filosim({"run", small_scene(dir).string(), "-o", out.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(out.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not a folder"), std::string::npos) << r.err;
  EXPECT_EQ(file_contents(out), "a file, not a folder");
}

// A folder that holds an earlier run and has been made read-only. Root writes into any folder,
// so as root the run is made as the unprivileged user `nobody` (setpriv).
TEST(OutputFailure, ReadOnlyOutputFolder) {
  const fs::path dir = fresh_folder("failure-read-only");
  const fs::path out = dir / "out";
  const std::string scene = small_scene(dir).string();
  ASSERT_EQ(run_filosim({"run", scene, "-o", out.string()}).exit_code, 0);
  const auto before = contents(out);
  std::vector<std::string> wrapper;
  if (geteuid() == 0) {
    if (!fs::exists("/usr/bin/setpriv")) GTEST_SKIP() << "root, and no setpriv to drop it";
    wrapper = {"/usr/bin/setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"};
  }
  fs::permissions(out, fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                  fs::perm_options::remove);
  FilosimProcess p({"run", scene, "-o", out.string()}, dir / "logs", false, wrapper);
  const ProcessResult r = p.wait();
  fs::permissions(out, fs::perms::owner_write, fs::perm_options::add);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write the output folder " + out.string()), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("Permission denied"), std::string::npos) << r.err;
  EXPECT_TRUE(contents(out) == before) << "the earlier run was changed";
}

// The disk fills up during the run, simulated by a file-size limit (prlimit): steps.csv, which
// grows every frame, reaches it after a few frames. The run stops with exit code 1 naming the
// file; the frames written before are complete, no temporary is left, steps.csv ends with a
// whole line, and run.json records the failure.
TEST(OutputFailure, AFullDiskKeepsTheFramesWrittenBefore) {
  if (!fs::exists("/usr/bin/prlimit")) GTEST_SKIP() << "no prlimit to limit the file size";
  const fs::path dir = fresh_folder("failure-full-disk");
  const fs::path out = dir / "out";
  SmallScene s;
  s.frames = 200;
  s.steps_per_frame = 20;  // about 2 kB of steps.csv per frame
  // The exact compliance keeps no rest-compliance cache in the checkpoint, which then grows by
  // only 0.6 kB per frame from 16 kB.
  s.extra = "[solver]\ncompliance = \"exact\"\n";
  const fs::path scene = write_text(dir, "long.toml", s.toml());
  // Above every other file (a frame's TIFF: 8 kB, run.json: 6 kB, the checkpoint: 28 kB
  // then), reached by steps.csv after about 20 frames.
  const long limit = 40000;
  FilosimProcess p({"run", scene.string(), "-o", out.string()}, dir / "logs", false,
                   {"/usr/bin/prlimit", "--fsize=" + std::to_string(limit), "--"});
  const ProcessResult r = p.wait();
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write " + (out / "steps.csv").string() + ": File too large"),
            std::string::npos)
      << r.err;

  const nlohmann::json report = nlohmann::json::parse(file_contents(out / "run.json"));
  EXPECT_FALSE(report["complete"].get<bool>());
  EXPECT_NE(report["error"].get<std::string>().find("steps.csv"), std::string::npos);
  const int written = report["frames_written"].get<int>();
  EXPECT_GE(written, 5);
  int tiffs = 0;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name[0] != '.' || name == ".filosim") << "left behind: " << e.path();
    if (e.path().extension() != ".tif") continue;
    ++tiffs;
    EXPECT_EQ(read_tiff_stack(e.path()).dims, Vec3i(kSizeX, kSizeY, kSizeZ)) << e.path();
  }
  EXPECT_EQ(tiffs, 4 * written);  // t, man_seg, man_track, fil per frame
  const std::string steps = file_contents(out / "steps.csv");
  EXPECT_LE(steps.size(), static_cast<std::size_t>(limit));
  EXPECT_EQ(steps.back(), '\n');
  // The per-run files that fit still record the frames written.
  std::ifstream tracks(out / "01_GT" / "TRA" / "man_track.txt");
  std::string line;
  ASSERT_TRUE(std::getline(tracks, line));
  EXPECT_EQ(line, "1 0 " + std::to_string(written - 1) + " 0");
}

}  // namespace
}  // namespace filosim::test

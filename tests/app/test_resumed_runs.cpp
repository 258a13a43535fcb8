// filosim run --resume (docs/outputs.md, "Checkpoints and --resume"): a run killed or stopped
// after a few frames and resumed leaves the same folder as a run that was never stopped, and a
// resume that cannot continue the run is refused.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "pipeline/small_scene.h"
#include "process.h"
#include "support/file_contents.h"

namespace filosim::test {
namespace {

namespace fs = std::filesystem;

// Six frames of two cells pressing on each other with every effect on: contacts of every class
// (warm-started impulses, held pairs, the warped compliance cache), filopodia with tip forces,
// the texture, optics with all noise, meshes, contact files, labels, the phantom, previews.
fs::path full_scene(const fs::path& dir) {
  SmallScene s;
  s.frames = 6;
  s.steps_per_frame = 3;
  s.cells = 2;
  s.pressing = true;
  s.collisions = R"(["body-body", "body-filopodium", "filopodium-filopodium", "self"])";
  s.optics =
      R"(["blur", "illumination", "shot-noise", "dark-current", "readout-noise", "background"])";
  s.meshes = true;
  s.phantom = true;
  s.contacts = true;
  return write_text(dir, "full.toml", s.toml());
}

// run.json without what measures time.
nlohmann::json without_timings(nlohmann::json j) {
  if (j.is_object()) {
    for (const char* key : {"seconds", "wall_seconds", "seeding_seconds"}) j.erase(key);
    for (auto& [key, value] : j.items()) value = without_timings(value);
  } else if (j.is_array()) {
    for (auto& value : j) value = without_timings(value);
  }
  return j;
}

// steps.csv without its wall-time columns (ms_dynamics, ms_detection, ms_response: the last).
std::string without_step_times(const std::string& csv) {
  std::istringstream lines(csv);
  std::string out;
  for (std::string line; std::getline(lines, line);) {
    for (int i = 0; i < 3; ++i) line.erase(line.rfind(','));
    out += line + '\n';
  }
  return out;
}

// Every file under `a` and `b` (the checkpoint's aside: `a` was never stopped and has none)
// has the same bytes in both, but for the timings of run.json and steps.csv.
void expect_same_outputs(const fs::path& a, const fs::path& b) {
  std::vector<std::string> names_a, names_b;
  for (const auto& e : fs::recursive_directory_iterator(a))
    if (e.is_regular_file()) names_a.push_back(fs::relative(e.path(), a).string());
  for (const auto& e : fs::recursive_directory_iterator(b))
    if (e.is_regular_file()) names_b.push_back(fs::relative(e.path(), b).string());
  std::sort(names_a.begin(), names_a.end());
  std::sort(names_b.begin(), names_b.end());
  ASSERT_EQ(names_a, names_b);
  ASSERT_GE(names_a.size(), 60u) << "the scene writes too little to compare";
  for (const std::string& name : names_a) {
    const std::string x = file_contents(a / name), y = file_contents(b / name);
    if (name == "run.json") {
      EXPECT_EQ(without_timings(nlohmann::json::parse(x)),
                without_timings(nlohmann::json::parse(y)));
    } else if (name == "steps.csv") {
      EXPECT_EQ(without_step_times(x), without_step_times(y));
    } else {
      EXPECT_TRUE(x == y) << name << " differs";
    }
  }
}

// Starts a run of `scene` into `out` and sends `signal` once frame 3 is being written, so that
// the checkpoint of frame 2 (at least) is in place; returns the exit code.
int stopped_run(const fs::path& scene, const fs::path& out, int signal) {
  FilosimProcess p({"run", scene.string(), "-o", out.string(), "-q"}, out.parent_path() / "logs");
  EXPECT_TRUE(wait_for_file(p, out / "01" / "t003.tif"))
      << "the run ended before it could be stopped";
  p.signal(signal);
  return p.wait().exit_code;
}

ino_t inode(const fs::path& p) {
  struct stat s {};
  EXPECT_EQ(::stat(p.c_str(), &s), 0) << p;
  return s.st_ino;
}

class ResumedRun : public ::testing::TestWithParam<StopSignal> {};

// Killed (SIGKILL: nothing is closed) or stopped (SIGTERM: the per-run files and run.json are
// written for the frames done, steps.csv holds steps past the checkpoint) after frame 2, then
// resumed: every file is the uninterrupted run's. The frames before the checkpoint are not made
// again (their files are the ones the stopped run wrote).
TEST_P(ResumedRun, LeavesTheFolderOfAnUninterruptedRun) {
  const StopSignal& stop = GetParam();
  const fs::path dir = fresh_folder(std::string("resume-") + stop.name);
  const fs::path scene = full_scene(dir);
  const ProcessResult whole = run_filosim({"run", scene.string(), "-o", (dir / "whole").string()});
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_FALSE(fs::exists(dir / "whole" / "checkpoint")) << "a finished run keeps its checkpoint";

  const fs::path out = dir / "resumed";
  ASSERT_EQ(stopped_run(scene, out, stop.signal), stop.exit_code);
  ASSERT_TRUE(fs::exists(out / "checkpoint" / "state.bin"));
  EXPECT_EQ(fs::exists(out / "run.json"), stop.signal != SIGKILL);
  const ino_t frame1 = inode(out / "01" / "t001.tif");
  const ProcessResult resumed =
      run_filosim({"run", scene.string(), "-o", out.string(), "--resume"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(inode(out / "01" / "t001.tif"), frame1) << "frame 1 was made again";
  EXPECT_FALSE(fs::exists(out / "checkpoint"));
  expect_same_outputs(dir / "whole", out);
}

INSTANTIATE_TEST_SUITE_P(Signals, ResumedRun,
                         ::testing::Values(StopSignal{SIGKILL, 128 + SIGKILL, "SIGKILL"},
                                           StopSignal{SIGTERM, 143, "SIGTERM"}),
                         [](const auto& info) { return std::string(info.param.name); });

// Every entry under `folder` with its bytes: what a refused resume must leave as it was.
std::map<std::string, std::string> contents(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(folder)) {
    files[fs::relative(e.path(), folder).string()] = e.is_regular_file() ? file_contents(e) : "";
  }
  return files;
}

// The scene file changed since the run began (one byte more, the same scene): exit 2, the
// message names the file, and the folder is left as it was.
TEST(ResumedRun, IsRefusedAfterTheSceneFileChanged) {
  const fs::path dir = fresh_folder("resume-changed");
  const fs::path scene = full_scene(dir);
  const fs::path out = dir / "out";
  ASSERT_EQ(stopped_run(scene, out, SIGKILL), 128 + SIGKILL);
  const auto before = contents(out);
  std::ofstream(scene, std::ios::app) << "\n";
  const ProcessResult r = run_filosim({"run", scene.string(), "-o", out.string(), "--resume"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(scene.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("changed"), std::string::npos) << r.err;
  EXPECT_TRUE(contents(out) == before) << "a refused resume changed the folder";
}

// Nothing to resume: a folder that is not filosim's, one without a checkpoint (killed before
// its first frame), a finished run; and --resume with --force. Each exit 2 with its reason.
TEST(ResumedRun, IsRefusedWithNothingToResume) {
  const fs::path dir = fresh_folder("resume-nothing");
  SmallScene s;
  s.frames = 2;
  const std::string scene = write_text(dir, "short.toml", s.toml()).string();
  const auto refused = [&](const fs::path& out, const std::string& why,
                           const std::vector<std::string>& more = {}) {
    std::vector<std::string> args{"run", scene, "-o", out.string(), "--resume"};
    args.insert(args.end(), more.begin(), more.end());
    const ProcessResult r = run_filosim(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
  };
  fs::create_directories(dir / "foreign");
  write_text(dir / "foreign", "notes.txt", "precious");
  refused(dir / "foreign", "not a filosim output");
  refused(dir / "missing", "not a filosim output");
  fs::create_directories(dir / "unstarted");
  write_text(dir / "unstarted", ".filosim", "filosim\n");
  refused(dir / "unstarted", "holds no checkpoint");

  const ProcessResult done = run_filosim({"run", scene, "-o", (dir / "done").string()});
  ASSERT_EQ(done.exit_code, 0) << done.err;
  refused(dir / "done", "finished");
  refused(dir / "done", "exclude each other", {"--force"});
  // The rigid engine's Bullet state cannot be saved: refused before the folder is looked at.
  refused(dir / "done", "not available with solver.engine = \"rigid\"", {"--engine", "rigid"});
}

}  // namespace
}  // namespace filosim::test

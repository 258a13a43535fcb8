// Runs that stop early, as a user stops them (kill -9, Ctrl-C, SIGTERM), and what the output
// folder holds then (docs/outputs.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "io/tiff.h"
#include "pipeline/small_scene.h"
#include "process.h"
#include "support/file_contents.h"

namespace filosim::test {
namespace {

namespace fs = std::filesystem;

constexpr int kStepsPerFrame = 4;

// A scene far too long to finish during a test: it is stopped once it has written a few frames.
fs::path long_scene(const fs::path& dir) {
  SmallScene s;
  s.cells = 2;
  s.collisions = "[\"body-body\"]";
  s.frames = 200;
  s.steps_per_frame = kStepsPerFrame;
  return write_text(dir, "long.toml", s.toml());
}

std::vector<std::string> lines_of(const fs::path& p) {
  const std::string text = file_contents(p);
  EXPECT_TRUE(text.empty() || text.back() == '\n') << p << " ends inside a line";
  std::vector<std::string> lines;
  std::istringstream split(text);
  for (std::string line; std::getline(split, line);) lines.push_back(line);
  return lines;
}

// Every line of a CSV file is whole: as many fields as its header.
void expect_whole_rows(const fs::path& p, const std::vector<std::string>& lines) {
  ASSERT_FALSE(lines.empty()) << p << " has no header";
  const auto fields = [](const std::string& l) { return std::count(l.begin(), l.end(), ','); };
  for (const std::string& line : lines)
    EXPECT_EQ(fields(line), fields(lines[0])) << p << ": " << line;
}

// steps.csv and contacts.csv grow frame by frame: the first frames' rows can be read while the
// run goes on, and after a kill -9 both files end with a complete frame.
TEST(InterruptedRun, StepsAndContactsAreWrittenAsTheRunGoes) {
  const fs::path dir = fresh_folder("interrupted-logs");
  const fs::path out = dir / "out";
  FilosimProcess p({"run", long_scene(dir).string(), "-o", out.string()}, dir / "logs");
  ASSERT_TRUE(wait_for_file(p, out / "01" / "t002.tif")) << "the run ended before frame 2";
  // Frames 1 and 2 are done: their steps are in the file although the run goes on.
  const std::vector<std::string> during = lines_of(out / "steps.csv");
  EXPECT_TRUE(p.running());
  EXPECT_GE(during.size(), 1u + 2 * kStepsPerFrame);
  expect_whole_rows(out / "steps.csv", during);
  EXPECT_EQ(lines_of(out / "contacts.csv").at(0), "frame,class,a,b,rows,total_force_pN,min_gap_um");

  p.signal(SIGKILL);
  EXPECT_EQ(p.wait().exit_code, 128 + SIGKILL);
  const std::vector<std::string> after = lines_of(out / "steps.csv");
  expect_whole_rows(out / "steps.csv", after);
  EXPECT_GE(after.size(), during.size());
  EXPECT_EQ((after.size() - 1) % kStepsPerFrame, 0u) << "steps.csv ends inside a frame";
  expect_whole_rows(out / "contacts.csv", lines_of(out / "contacts.csv"));
}

// A short scene, to rerun into a folder.
fs::path short_scene(const fs::path& dir) {
  SmallScene s;
  s.frames = 2;
  return write_text(dir, "short.toml", s.toml());
}

// Every entry under `folder`, as paths relative to it.
std::vector<std::string> tree(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(folder)) {
    names.push_back(fs::relative(e.path(), folder).string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// The folder of a killed run (no run.json) is filosim's: a plain rerun refuses it and says that
// --force replaces it; with --force the new run replaces it whole.
TEST(InterruptedRun, ForceReplacesAKilledRunsFolder) {
  const fs::path dir = fresh_folder("interrupted-force");
  const fs::path out = dir / "out";
  {
    FilosimProcess p({"run", long_scene(dir).string(), "-o", out.string()}, dir / "logs");
    ASSERT_TRUE(wait_for_file(p, out / "01" / "t002.tif")) << "the run ended before frame 2";
    p.signal(SIGKILL);
    p.wait();
  }
  ASSERT_FALSE(fs::exists(out / "run.json"));
  const std::vector<std::string> killed = tree(out);

  const std::string scene = short_scene(dir).string();
  const ProcessResult refused = run_filosim({"run", scene, "-o", out.string()});
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
  EXPECT_EQ(tree(out), killed) << "a refused run changed the folder";

  const ProcessResult forced = run_filosim({"run", scene, "-o", out.string(), "--force"});
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_TRUE(fs::exists(out / "run.json"));
  EXPECT_TRUE(fs::exists(out / "01" / "t001.tif"));
  EXPECT_FALSE(fs::exists(out / "01" / "t002.tif")) << "the killed run's frames are left";
  for (const std::string& name : tree(out)) {
    // Hidden names are temporaries, save the folder's marker (docs/outputs.md).
    const std::string file = fs::path(name).filename().string();
    EXPECT_TRUE(file[0] != '.' || file == ".filosim") << "left behind: " << name;
  }
}

// --force never replaces a folder that filosim did not write: exit 2, a message saying why,
// and the folder as it was.
TEST(InterruptedRun, ForceRefusesAForeignFolder) {
  const fs::path dir = fresh_folder("interrupted-foreign");
  const fs::path out = dir / "thesis";
  fs::create_directories(out / "figures");
  write_text(out, "thesis.tex", "precious");
  write_text(out / "figures", "cells.png", "also precious");
  const std::vector<std::string> before = tree(out);
  const ProcessResult r =
      run_filosim({"run", short_scene(dir).string(), "-o", out.string(), "--force"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("not written by filosim"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(out.string()), std::string::npos) << r.err;
  EXPECT_EQ(tree(out), before);
}

// `compare` follows the same rules for its folder: one left by a killed comparison (the
// markers, the fem run's first frame, no compare.json) is refused without --force, naming it,
// and replaced with it.
TEST(InterruptedRun, CompareForceReplacesAKilledComparison) {
  const fs::path dir = fresh_folder("interrupted-compare");
  const fs::path out = dir / "out";
  fs::create_directories(out / "fem" / "01");
  write_text(out, ".filosim", "filosim\n");
  write_text(out / "fem", ".filosim", "filosim\n");
  write_text(out / "fem" / "01", "t000.tif", "the killed run's frame");
  const std::string scene = short_scene(dir).string();
  const ProcessResult refused = run_filosim({"compare", scene, "-o", out.string()});
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
  EXPECT_TRUE(fs::exists(out / "fem" / "01" / "t000.tif"));
  const ProcessResult forced = run_filosim({"compare", scene, "-o", out.string(), "--force"});
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_TRUE(fs::exists(out / "compare.json"));
  EXPECT_TRUE(fs::exists(out / "fem" / "run.json"));
  EXPECT_TRUE(fs::exists(out / "rigid" / "run.json"));
}

// Hidden names are temporaries, save the folder's marker (docs/outputs.md).
bool is_hidden_temporary(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.front() == '.' && name != ".filosim";
}

class StoppedRun : public ::testing::TestWithParam<StopSignal> {};

// Ctrl-C or SIGTERM during a run: the step under way is finished, then the run stops with exit
// code 130 or 143; every file under its final name is complete (every TIFF reads back whole,
// the frames are 0 … n−1 for the n frames run.json reports written), no temporary file is
// left, and run.json says the run is incomplete and which signal stopped it.
TEST_P(StoppedRun, EndsWithCompleteFiles) {
  const StopSignal& stop = GetParam();
  const fs::path dir = fresh_folder(std::string("interrupted-") + stop.name);
  const fs::path out = dir / "out";
  FilosimProcess p({"run", long_scene(dir).string(), "-o", out.string()}, dir / "logs");
  ASSERT_TRUE(wait_for_file(p, out / "01" / "t002.tif")) << "the run ended before frame 2";
  p.signal(stop.signal);
  const ProcessResult r = p.wait();
  EXPECT_EQ(r.exit_code, stop.exit_code) << r.err;
  EXPECT_NE(r.err.find(std::string("interrupted (") + stop.name + ")"), std::string::npos) << r.err;

  ASSERT_TRUE(fs::exists(out / "run.json"));
  const nlohmann::json report = nlohmann::json::parse(file_contents(out / "run.json"));
  EXPECT_FALSE(report["complete"].get<bool>());
  EXPECT_EQ(report["interrupted_by"], stop.name);
  EXPECT_FALSE(report.contains("error"));
  const int written = report["frames_written"].get<int>();
  EXPECT_GE(written, 3);
  EXPECT_LT(written, 200);

  int tiffs = 0;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    EXPECT_FALSE(is_hidden_temporary(e.path())) << "left behind: " << e.path();
    if (e.path().extension() != ".tif") continue;
    ++tiffs;
    const std::string name = e.path().stem().string();
    const int frame = std::stoi(name.substr(name.find_first_of("0123456789")));
    EXPECT_LT(frame, written) << e.path();
    const TiffStack stack = read_tiff_stack(e.path());
    EXPECT_EQ(stack.dims, Vec3i(kSizeX, kSizeY, kSizeZ)) << e.path();
  }
  EXPECT_EQ(tiffs, 4 * written);  // t, man_seg, man_track, fil per frame
  // The ground truth of the frames written is complete too: tracks cover exactly them.
  std::ifstream tracks(out / "01_GT" / "TRA" / "man_track.txt");
  std::string line;
  ASSERT_TRUE(std::getline(tracks, line));
  EXPECT_EQ(line, "1 0 " + std::to_string(written - 1) + " 0");
  // steps.csv holds the steps of the frames written, and those of the frame under way up to
  // the step that was finished.
  const std::vector<std::string> steps = lines_of(out / "steps.csv");
  expect_whole_rows(out / "steps.csv", steps);
  EXPECT_GE(steps.size(), 1u + (written - 1) * kStepsPerFrame);
  EXPECT_LE(steps.size(), 1u + written * kStepsPerFrame);
}

INSTANTIATE_TEST_SUITE_P(Signals, StoppedRun,
                         ::testing::Values(StopSignal{SIGINT, 130, "SIGINT"},
                                           StopSignal{SIGTERM, 143, "SIGTERM"}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace filosim::test

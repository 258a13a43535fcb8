// The command line running scenes: exit codes of runs that fail (bad geometry, numerical
// failure), `validate`'s output, the progress bar. Runs stopped by a signal:
// test_interrupted_runs.cpp.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "pipeline/small_scene.h"
#include "process.h"
#include "scene/loader.h"
#include "support/test_paths.h"

namespace filosim::test {
namespace {

namespace fs = std::filesystem;

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// Two spheres of radius 2 µm whose centres are 3 µm apart.
std::string overlapping_cells() {
  SmallScene s;
  s.cells = 2;
  std::string text = s.toml();
  text.replace(text.find("\"8.8 um\", \"4 um\""), 16, "\"6.2 um\", \"4 um\"");
  return text;
}

TEST(CliRun, OverlappingCellsExitWithTwoAndWriteNothing) {
  const fs::path dir = fresh_folder("cli-overlap");
  const fs::path scene = write_text(dir, "overlap.toml", overlapping_cells());
  const ProcessResult v = run_filosim({"validate", scene.string()});
  EXPECT_EQ(v.exit_code, 2) << v.err;
  EXPECT_NE(v.err.find("overlap.toml"), std::string::npos) << v.err;
  EXPECT_NE(v.err.find("cell[2]"), std::string::npos) << v.err;
  const ProcessResult r = run_filosim({"run", scene.string(), "-o", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A PSF file that is not a TIFF is found only when the microscope is built: still bad input,
// and still nothing written.
TEST(CliRun, AnUnreadablePsfFileExitsWithTwoAndWritesNothing) {
  const fs::path dir = fresh_folder("cli-bad-psf");
  write_text(dir, "psf.tif", "this is not a TIFF file");
  SmallScene s;
  s.optics = "[\"blur\"]";
  std::string text = s.toml();
  text.replace(text.find("oversampling"), 0,
               "psf = { model = \"file\", file = \"psf.tif\", voxel_size = [\"0.1 um\", \"0.1 "
               "um\", \"0.2 um\"] }\n");
  const fs::path scene = write_text(dir, "scene.toml", text);
  const ProcessResult r = run_filosim({"run", scene.string(), "-o", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("psf.tif"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// The 4-frame small scene with its 20 pN tip force replaced by `force`, written into a fresh
// folder `name`; returns the scene file.
fs::path small_scene_with_tip_force(const std::string& name, const std::string& force) {
  SmallScene s;
  s.frames = 4;
  std::string text = s.toml();
  text.replace(text.find("\"20 pN\""), 7, "\"" + force + "\"");
  return write_text(fresh_folder(name), "scene.toml", text);
}

// A tip force of 10^300 pN on a thin filopodium: the step's numbers overflow, and the run
// stops with a runtime failure (1), recording it in run.json, instead of writing noise.
TEST(CliRun, ANumericalFailureExitsWithOneAndIsRecorded) {
  const fs::path scene = small_scene_with_tip_force("cli-numerical", "1e300 pN");
  const fs::path out = scene.parent_path() / "out";
  const ProcessResult r = run_filosim({"run", scene.string(), "-o", out.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
  ASSERT_TRUE(fs::exists(out / "run.json"));
  const nlohmann::json report = read_json(out / "run.json");
  EXPECT_FALSE(report["complete"].get<bool>());
  EXPECT_TRUE(report["error"].is_string());
  // The failed run's folder is recognised as filosim's: a rerun may replace it.
  const ProcessResult again = run_filosim({"run", scene.string(), "-o", out.string()});
  EXPECT_EQ(again.exit_code, 1) << again.err;
}

// A finite but far too large tip force (1e7 pN on a 20 pN scene): nothing overflows, but the
// filopodium jumps by micrometres in one step. The motion guard stops the run there (exit 1),
// naming the step, the filopodium and the node, and keeps the frames already written.
TEST(CliRun, ABlownUpStepExitsWithOneNamingTheFilopodium) {
  const fs::path scene = small_scene_with_tip_force("cli-blow-up", "1e7 pN");
  const fs::path out = scene.parent_path() / "out";
  const ProcessResult r = run_filosim({"run", scene.string(), "-o", out.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("max_step_motion"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("of cell1.fil"), std::string::npos) << r.err;
  const nlohmann::json report = read_json(out / "run.json");
  EXPECT_FALSE(report["complete"].get<bool>());
  EXPECT_NE(report["error"].get<std::string>().find("step "), std::string::npos);
  EXPECT_GE(report["frames_written"].get<int>(), 1);
}

// `validate` prints the resolved scene; that text loads again to the same scene.
TEST(CliRun, ValidatePrintsTomlThatLoadsAgain) {
  const fs::path dir = fresh_folder("cli-validate");
  SmallScene s;
  s.cells = 2;
  s.collisions = "[\"body-body\"]";
  const fs::path scene = write_text(dir, "scene.toml", s.toml());
  const ProcessResult r = run_filosim({"validate", scene.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path resolved = write_text(dir, "resolved.toml", r.out);
  Scene original = load_scene(scene);
  Scene again = load_scene(resolved);
  EXPECT_TRUE(again == original) << r.out;
  const ProcessResult twice = run_filosim({"validate", resolved.string()});
  EXPECT_EQ(twice.exit_code, 0) << twice.err;
  EXPECT_EQ(twice.out, r.out);
}

// A carriage return that is not the terminal's end of line ("\r\n": the pseudo-terminal turns
// each "\n" into it): the progress bar's redraw.
bool redraws(const std::string& err) {
  for (std::size_t i = err.find('\r'); i != std::string::npos; i = err.find('\r', i + 1)) {
    if (i + 1 >= err.size() || err[i + 1] != '\n') return true;
  }
  return false;
}

// The progress bar is drawn on a terminal only, and never with --quiet.
TEST(CliRun, ProgressBarOnlyOnATerminal) {
  const fs::path dir = fresh_folder("cli-progress");
  SmallScene s;
  s.images = false;
  s.texture = false;
  s.frames = 4;
  const std::string scene = write_text(dir, "scene.toml", s.toml()).string();
  const std::regex bar(R"(filosim \[[#.]+\] \d+/4)");
  {
    const ProcessResult r = run_filosim({"run", scene, "-o", (dir / "file").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_FALSE(redraws(r.err)) << r.err;
    EXPECT_FALSE(std::regex_search(r.err, bar)) << r.err;
  }
  {
    FilosimProcess p({"run", scene, "-o", (dir / "terminal").string()}, dir / "t", true);
    const ProcessResult r = p.wait();
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::regex_search(r.err, bar)) << r.err;
    EXPECT_TRUE(redraws(r.err)) << r.err;
  }
  {
    FilosimProcess p({"run", scene, "-o", (dir / "quiet").string(), "--quiet"}, dir / "q", true);
    const ProcessResult r = p.wait();
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_FALSE(std::regex_search(r.err, bar)) << r.err;
    EXPECT_FALSE(redraws(r.err)) << r.err;
  }
}

// Every example scene starts with a comment saying what it shows, and passes `validate`
// (geometry included) without a warning.
TEST(Examples, EachHasACommentHeaderAndValidatesCleanly) {
  const fs::path folder = fs::path(::filosim::test::source_dir()) / "scenes" / "examples";
  int examples = 0;
  for (const auto& e : fs::directory_iterator(folder)) {
    if (e.path().extension() != ".toml") continue;
    ++examples;
    std::ifstream in(e.path());
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first.rfind("# ", 0), 0u) << e.path() << " starts with " << first;
    const ProcessResult r = run_filosim({"validate", e.path().string()});
    EXPECT_EQ(r.exit_code, 0) << e.path() << ": " << r.err;
    EXPECT_EQ(r.err.find("warning"), std::string::npos) << e.path() << ": " << r.err;
    EXPECT_NE(r.out.find("[scene]"), std::string::npos) << e.path();
  }
  EXPECT_GE(examples, 4);
}

// Each example runs to the end as a user would run it (they are small: seconds each).
TEST(Examples, EachRunsToTheEnd) {
  const fs::path folder = fs::path(::filosim::test::source_dir()) / "scenes" / "examples";
  const fs::path outs = fresh_folder("examples");
  for (const auto& e : fs::directory_iterator(folder)) {
    if (e.path().extension() != ".toml") continue;
    const fs::path out = outs / e.path().stem();
    const ProcessResult r = run_filosim({"run", e.path().string(), "-o", out.string(), "--quiet"});
    EXPECT_EQ(r.exit_code, 0) << e.path() << ": " << r.err;
    ASSERT_TRUE(fs::exists(out / "run.json")) << e.path();
    const nlohmann::json report = read_json(out / "run.json");
    EXPECT_TRUE(report["complete"].get<bool>()) << e.path();
    EXPECT_EQ(report["frames_written"], load_scene(e.path()).info.frames) << e.path();
  }
}

}  // namespace
}  // namespace filosim::test

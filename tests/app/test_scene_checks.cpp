// Wrong or risky scenes through the command line, as a user meets them: errors exit with 2,
// name file, line and key once per mistake and write nothing; warnings name what a run would
// do that the user may not mean, and let it go ahead.
#include <gtest/gtest.h>

#include <time.h>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/small_scene.h"
#include "process.h"

namespace filosim::test {
namespace {

namespace fs = std::filesystem;

// One ball-shaped cell of radius 2.5 µm at (6, 6, 5) in a 16 × 12 × 10 µm domain, with
// obstacle contacts on. `body`, `filopodia`, `obstacles` and `extra` replace the parts named.
struct CheckScene {
  std::string center = R"(["6 um", "6 um", "5 um"])";
  std::string radius = R"("2.5 um")";
  std::string filopodia;    ///< a `filopodia = {...}` line for the cell, or nothing
  std::string cell_tables;  ///< sub-tables of the cell ([[cell.filopodium]])
  std::string waypoint = R"({ frame = 2, position = ["6.05 um", "6 um", "5 um"] })";
  std::string obstacles;  ///< [[obstacle]] tables
  int steps_per_frame = 2;
  bool cell = true;
  std::string scene_extra;
  std::string extra;
  std::string toml() const {
    const std::string cell_text = "[[cell]]\nmaterial = \"body\"\nbody = { center = " + center +
                                  ", radius = " + radius + ", mesh_size = \"1 um\" }\n" +
                                  filopodia + "\n" + "trajectory = { waypoints = [ " + waypoint +
                                  " ] }\n" + cell_tables;
    return "format = 1\n[scene]\nseed = 1\nframes = 3\nsteps_per_frame = " +
           std::to_string(steps_per_frame) +
           "\ntime_step = \"0.01 s\"\n"
           "domain = { min = [\"0 um\", \"0 um\", \"0 um\"], max = [\"16 um\", \"12 um\", "
           "\"10 um\"] }\n" +
           scene_extra +
           "[effects]\ncollisions = [\"obstacle\", \"self\"]\n"
           "[materials.body]\nyoung = \"10 kPa\"\npoisson = 0.45\n"
           "[materials.fil]\nyoung = \"500 kPa\"\npoisson = 0.4\n" +
           (cell ? cell_text : "") + obstacles +
           "[microscope]\nvoxel_size = [\"0.5 um\", \"0.5 um\", \"1 um\"]\n" + extra;
  }
};

int line_of(const std::string& text, const std::string& needle) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find(needle), '\n'));
}

std::string at_line(const std::string& file, const std::string& text, const std::string& needle) {
  return file + ":" + std::to_string(line_of(text, needle)) + ":";
}

// Runs `validate` and `run` on the scene: both must refuse it with exit code 2, say
// `message`, and leave no output folder.
ProcessResult refused(const std::string& name, const std::string& text,
                      const std::string& message) {
  const fs::path dir = fresh_folder("checks-" + name);
  const fs::path scene = write_text(dir, name + ".toml", text);
  const fs::path out = dir / "out";
  ProcessResult first;
  for (const char* command : {"validate", "run"}) {
    std::vector<std::string> args{command, scene.string()};
    if (std::string(command) == "run") args.insert(args.end(), {"-o", out.string()});
    const ProcessResult r = run_filosim(args, 60.0);
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << command << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << command;
    if (first.exit_code < 0) first = r;
  }
  return first;
}

TEST(SceneChecks, ACellInsideABoxObstacleIsRefusedNamingBoth) {
  CheckScene s;
  s.obstacles =
      "[[obstacle]]\nshape = \"box\"\ncenter = [\"6 um\", \"6 um\", \"5 um\"]\n"
      "half_extents = [\"4 um\", \"4 um\", \"4 um\"]\n";
  const std::string text = s.toml();
  const ProcessResult r = refused("in-box", text, "starts too close to obstacle 1 (box)");
  EXPECT_NE(r.err.find("the body of cell 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("interpenetrate by"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(at_line("in-box.toml", text, "[[cell]]")), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(at_line("in-box.toml", text, "[[obstacle]]") + "1: obstacle[1]: "),
            std::string::npos)
      << r.err;
}

TEST(SceneChecks, ABodyThroughAPlaneOrAWallIsRefused) {
  CheckScene plane;
  plane.obstacles =
      "[[obstacle]]\nshape = \"plane\"\npoint = [\"0 um\", \"0 um\", \"3 um\"]\n"
      "normal = [0, 0, 1]\n";
  refused("through-plane", plane.toml(), "starts too close to obstacle 1 (plane)");
  // Walls on, the cell resting on the floor (z = 0): its lowest faces, within the 1 µm mesh's
  // sagitta (0.05 µm) of it, are closer than the kept gap of 0.2 µm.
  CheckScene wall;
  wall.center = R"(["6 um", "6 um", "2.5 um"])";
  wall.waypoint = R"({ frame = 2, position = ["6.05 um", "6 um", "2.5 um"] })";
  wall.scene_extra = "walls = true\n";
  wall.extra = "[solver]\ncontact_distance = \"0.2 um\"\n";
  refused("near-wall", wall.toml(), "starts too close to the walls");
}

// A cell resting 0.05 µm above a coverslip: generated filopodia that would dip below it are
// re-drawn, so the scene validates and runs, and none starts below the plane.
TEST(SceneChecks, GeneratedFilopodiaAreRedrawnClearOfAPlane) {
  CheckScene s;
  s.center = R"(["8 um", "6 um", "3 um"])";
  s.waypoint = R"({ frame = 2, position = ["8.05 um", "6 um", "2.95 um"] })";
  s.filopodia =
      R"(filopodia = { count = 12, material = "fil", length = ["2 um", "3 um"], radius = "0.15 um" })";
  s.obstacles =
      "[[obstacle]]\nshape = \"plane\"\npoint = [\"0 um\", \"0 um\", \"0.45 um\"]\n"
      "normal = [0, 0, 1]\n";
  s.extra = "[output]\nimages = false\npreviews = false\n";
  const fs::path dir = fresh_folder("checks-coverslip");
  const fs::path scene = write_text(dir, "coverslip.toml", s.toml());
  const ProcessResult v = run_filosim({"validate", scene.string()}, 60.0);
  EXPECT_EQ(v.exit_code, 0) << v.err;
  const ProcessResult r = run_filosim({"run", scene.string(), "-o", (dir / "out").string()}, 60.0);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir / "out" / "01_GT" / "FIL" / "filopodia.json");
  const nlohmann::json filopodia = nlohmann::json::parse(in)["filopodia"];
  ASSERT_EQ(filopodia.size(), 12u);
  // Every node at the start: above the plane by the radius and the kept gap.
  double lowest = 1e9;
  for (const auto& f : filopodia) {
    for (const auto& node : f["frames"][0]["centerline_um"]) {
      lowest = std::min(lowest, node[2].get<double>());
    }
  }
  EXPECT_GE(lowest, 0.45 + 0.15 + 0.01 - 1e-9);
}

// Explicit filopodia are not moved: one that starts through a plane is an error naming the
// obstacle and the gap.
TEST(SceneChecks, AnExplicitFilopodiumThroughAPlaneIsRefused) {
  CheckScene s;
  s.center = R"(["8 um", "6 um", "3 um"])";
  s.waypoint = R"({ frame = 2, position = ["8.05 um", "6 um", "3 um"] })";
  s.cell_tables =
      "[[cell.filopodium]]\ndirection = [0, 0, -1]\nlength = \"1.5 um\"\nradius = \"0.15 um\"\n"
      "material = \"fil\"\n";
  s.obstacles =
      "[[obstacle]]\nshape = \"plane\"\npoint = [\"0 um\", \"0 um\", \"0.2 um\"]\n"
      "normal = [0, 0, 1]\n";
  const ProcessResult r =
      refused("explicit-plane", s.toml(), "within contact distance of obstacle 1 (gap down to");
  EXPECT_NE(r.err.find("explicit filopodium 1"), std::string::npos) << r.err;
}

// ---- One error per mistake -------------------------------------------------------------------

int error_count(const std::string& err) {
  int n = 0;
  for (std::size_t at = err.find("error:"); at != std::string::npos;
       at = err.find("error:", at + 1))
    ++n;
  return n;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(SceneChecks, EachMistakeIsReportedOnce) {
  const std::string good = CheckScene{}.toml();
  struct Case {
    std::string name, text, message;
  };
  const std::vector<Case> cases{
      // A bad unit in a present key: not also "required key is missing".
      {"bad-unit", replaced(good, R"(radius = "2.5 um")", R"(radius = "2.5 uum")"),
       "unknown unit 'uum'"},
      // A misspelt required key: one message that says both, and no follow-on shift error
      // measured from a centre of (0, 0, 0).
      {"centre", replaced(good, "center =", "centre ="),
       "unknown key `centre` (did you mean `center`? It is required.)"},
      // A missing [scene]: not also "the centre is outside the domain".
      {"no-scene", replaced(good, "[scene]\nseed = 1\n", "[sceen]\nseed = 1\n"),
       "required table [scene] is missing"},
  };
  for (const Case& c : cases) {
    const ProcessResult r = refused(c.name, c.text, c.message);
    EXPECT_EQ(error_count(r.err), c.name == "no-scene" ? 2 : 1) << c.name << ": " << r.err;
  }
}

TEST(SceneChecks, DerivedNumbersAreRoundedAndAFolderIsNamed) {
  CheckScene s;
  s.waypoint = R"({ frame = 2, position = ["7 um", "6 um", "5 um"] })";  // 0.25 µm per step
  const ProcessResult r = refused("shift", s.toml(), "needs a shift of 0.25 um per step");
  EXPECT_EQ(error_count(r.err), 1) << r.err;
  CheckScene odd;
  odd.waypoint = R"({ frame = 2, position = ["6.7 um", "6 um", "5 um"] })";  // 0.175 µm
  refused("shift-odd", odd.toml(), "needs a shift of 0.175 um per step");
  CheckScene third;
  third.waypoint = R"({ frame = 2, position = ["6.4 um", "6.1 um", "5 um"] })";  // 0.103078…
  refused("shift-third", third.toml(), "needs a shift of 0.103 um per step from frame 0");

  const fs::path dir = fresh_folder("checks-folder");
  const ProcessResult folder = run_filosim({"validate", dir.string()});
  EXPECT_EQ(folder.exit_code, 2);
  EXPECT_NE(folder.err.find("is a directory, not a scene file"), std::string::npos) << folder.err;
  EXPECT_EQ(error_count(folder.err), 1) << folder.err;
}

TEST(SceneChecks, AFilopodiumThatFitsNowhereNamesItsSize) {
  CheckScene s;
  s.filopodia = R"(filopodia = { count = 2, material = "fil", length = "2 um", radius = "3 um" })";
  refused("fat-filopodium", s.toml(), "radius 3 µm, length 2 µm");
}

// ---- Warnings: the run goes ahead
// ----------------------------------------------------------------

ProcessResult validated(const std::string& name, const std::string& text) {
  const fs::path dir = fresh_folder("checks-" + name);
  const ProcessResult r = run_filosim({"validate", write_text(dir, name + ".toml", text).string()});
  EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
  return r;
}

TEST(SceneChecks, RiskyScenesWarnAndValidate) {
  struct Case {
    std::string name, text, warning;
  };
  CheckScene late;
  late.waypoint =
      R"({ frame = 2, position = ["6.05 um", "6 um", "5 um"] }, { frame = 50, position = ["8 um", "6 um", "5 um"] })";
  CheckScene away;
  away.steps_per_frame = 1000;  // slow enough for max_shift_per_step
  away.waypoint = R"({ frame = 2, position = ["40 um", "6 um", "5 um"] })";
  CheckScene no_cells;
  no_cells.cell = false;
  const std::string coarse_mesh =
      replaced(CheckScene{}.toml(), R"(mesh_size = "1 um")", R"(mesh_size = "4 um")");
  const std::vector<Case> cases{
      {"no-cells", no_cells.toml(), "the scene has no [[cell]]"},
      {"late-waypoint", late.toml(),
       "waypoints[2] is at frame 50, after the last frame (2): the run ends before the core gets "
       "there"},
      {"leaves", away.toml(),
       "waypoints[1] at [40 um, 6 um, 5 um] is outside the domain: the cell's centre leaves the "
       "imaged volume"},
      {"tiny-frame",
       replaced(CheckScene{}.toml(), "[microscope]\n", "[microscope]\nsize = [4, 24, 10]\n"),
       "microscope.size: the frame is 2 um along x, less than cell 1 (at least 5 um across)"},
      {"coarse-voxels",
       replaced(CheckScene{}.toml(), R"(voxel_size = ["0.5 um", "0.5 um", "1 um"])",
                R"(voxel_size = ["20 um", "20 um", "20 um"])"),
       "cell 1 is 5 um across, less than two voxels along x"},
      {"coarse-mesh", coarse_mesh, "% less volume than the body asked for"},
  };
  for (const Case& c : cases) {
    const ProcessResult r = validated(c.name, c.text);
    EXPECT_NE(r.err.find("warning:"), std::string::npos) << c.name;
    EXPECT_NE(r.err.find(c.warning), std::string::npos) << c.name << ": " << r.err;
  }
}

// A mesh size that would take minutes is announced before meshing starts, with the estimate;
// and the mesher, which has no stopping point inside, ends at a second Ctrl-C.
TEST(SceneChecks, AHugeMeshIsAnnouncedBeforeMeshingAndASecondInterruptEndsIt) {
  const std::string text =
      replaced(CheckScene{}.toml(), R"(mesh_size = "1 um")", R"(mesh_size = "0.05 um")");
  const fs::path dir = fresh_folder("checks-huge-mesh");
  const fs::path scene = write_text(dir, "huge.toml", text);
  FilosimProcess p({"validate", scene.string()}, dir);
  // The warning comes from the loader, within a fraction of a second; meshing then takes
  // minutes.
  for (int i = 0; i < 100 && p.running(); ++i) {
    struct timespec pause {
      0, 20'000'000
    };
    nanosleep(&pause, nullptr);
    std::ifstream err(dir / "stderr.txt");
    const std::string so_far((std::istreambuf_iterator<char>(err)), {});
    if (so_far.find("tetrahedra") != std::string::npos) break;
  }
  ASSERT_TRUE(p.running());
  p.signal(SIGINT);
  // Apart, so that the two are not merged into one pending signal.
  struct timespec apart {
    0, 200'000'000
  };
  nanosleep(&apart, nullptr);
  p.signal(SIGINT);
  const ProcessResult r = p.wait(10.0);
  EXPECT_EQ(r.exit_code, 128 + SIGINT) << r.err;
  EXPECT_NE(r.err.find("mesh_size: gives about 4.7e+06 tetrahedra (more than 10^6)"),
            std::string::npos)
      << r.err;
}

// validate says what the run costs, on stderr; stdout stays the resolved scene.
TEST(SceneChecks, ValidatePrintsTheRunsSize) {
  CheckScene s;
  s.filopodia =
      R"(filopodia = { count = 2, material = "fil", length = "2 um", radius = "0.15 um" })";
  const ProcessResult r = validated("estimate", s.toml());
  EXPECT_NE(r.err.find("estimate: bodies: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("filopodia: 2 with "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" steps"), std::string::npos) << r.err;
  // 16 × 12 × 10 µm at 0.5 × 0.5 × 1 µm; image, SEG, TRA and FIL at 2 bytes a voxel, 3 frames.
  EXPECT_NE(r.err.find("frames: 32 x 24 x 10 voxels, 0.0614 MB each, 0.184 MB in all"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out.find("estimate: "), std::string::npos);
}

}  // namespace
}  // namespace filosim::test

// Wrong or risky scenes through the command line, as a user meets them: errors exit with 2,
// name file, line and key once per mistake and write nothing; warnings name what a run would
// do that the user may not mean, and let it go ahead.
#include <gtest/gtest.h>

#include <algorithm>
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
  std::string scene_extra;
  std::string extra;
  std::string toml() const {
    return "format = 1\n[scene]\nseed = 1\nframes = 3\nsteps_per_frame = 2\n"
           "time_step = \"0.01 s\"\n"
           "domain = { min = [\"0 um\", \"0 um\", \"0 um\"], max = [\"16 um\", \"12 um\", "
           "\"10 um\"] }\n" +
           scene_extra +
           "[effects]\ncollisions = [\"obstacle\", \"self\"]\n"
           "[materials.body]\nyoung = \"10 kPa\"\npoisson = 0.45\n"
           "[materials.fil]\nyoung = \"500 kPa\"\npoisson = 0.4\n"
           "[[cell]]\nmaterial = \"body\"\nbody = { center = " +
           center + ", radius = " + radius + ", mesh_size = \"1 um\" }\n" + filopodia + "\n" +
           "trajectory = { waypoints = [ " + waypoint + " ] }\n" + cell_tables + obstacles +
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

}  // namespace
}  // namespace filosim::test

// The rigid engine through the command line: every scene of scenes/paper/ (cut to the frames
// where contacts begin) and scenes/examples/ runs with `--engine rigid` and writes the same
// outputs as the FEM engine; two rigid cells driven into each other report, per frame, the
// interpenetration that an independent audit of their exported meshes finds, and cannot
// flatten: they lag their trajectories instead; `filosim compare` writes all its files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "scene_cut.h"
#include "support/run_outputs.h"
#include "support/test_paths.h"

namespace filosim::test {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = ::filosim::test::source_dir();
const fs::path kWork = fs::path(::filosim::test::binary_dir()) / "tests" / "rigid";

int run(const std::string& args) {
  const std::string command =
      std::string("\"") + ::filosim::test::executable() + "\" " + args + " --quiet --threads 1";
  return std::system(command.c_str());
}

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

std::vector<std::vector<std::string>> read_csv(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

// The keys run.json's "mechanics" has for either engine (docs/outputs.md).
const std::set<std::string> kMechanicsKeys = {"steps",
                                              "contacts_total",
                                              "deferred_rows_total",
                                              "steps_resolved",
                                              "max_penetration_um",
                                              "max_attachment_error_um",
                                              "pgs_iterations_mean",
                                              "pgs_iterations_max",
                                              "steps_at_max_iterations",
                                              "fast_filopodium_steps",
                                              "infeasible_steps",
                                              "epa_contacts",
                                              "body_cg_iterations_mean",
                                              "body_factorizations"};

// Per frame, the max_penetration_um steps.csv reports for the step that ends the frame equals
// the independent audit's deepest interpenetration of the exported meshes (to its accuracy).
// Returns the deepest reported.
double expect_reported_penetration_is_audited(const fs::path& out) {
  const auto steps = read_csv(out / "steps.csv");
  std::map<int, double> reported;  // frame → the value of its last step (column 7)
  for (std::size_t i = 1; i < steps.size(); ++i) {
    reported[std::stoi(steps[i][1])] = std::stod(steps[i][7]);
  }
  double deepest = 0.0;
  for (const FrameAudit& frame : audit_run(out)) {
    if (frame.frame == 0) continue;
    double audited = 0.0;
    for (const PairSeparation& p : frame.pairs) audited = std::max(audited, -p.distance_um);
    EXPECT_NEAR(reported.at(frame.frame), audited, 2e-3) << "frame " << frame.frame;
    deepest = std::max(deepest, reported.at(frame.frame));
  }
  return deepest;
}

struct SceneCase {
  const char* path;  ///< under scenes/
  /// Paper scenes: the frames where the contacts begin, as tests/scenes cuts them
  /// (scene_cut.h); frames = 0: the whole scene.
  CutSpec cut = {.first_frame = 0, .frames = 0, .threads = 1};
};

void PrintTo(const SceneCase& c, std::ostream* os) { *os << c.path; }

class RigidScene : public ::testing::TestWithParam<SceneCase> {};

TEST_P(RigidScene, RunsThroughTheCliWithTheSameOutputs) {
  const SceneCase& c = GetParam();
  const fs::path stem = fs::path(c.path).stem();
  const fs::path work = kWork / stem;
  fs::path scene = kSource / "scenes" / c.path;
  if (c.cut.frames > 0) scene = write_scene_cut(scene, work, c.cut);
  const fs::path out = work / "out";
  ASSERT_EQ(run("run \"" + scene.string() + "\" -o \"" + out.string() + "\" --engine rigid"), 0);

  const nlohmann::json r = read_json(out / "run.json");
  EXPECT_EQ(r["engine"], "rigid");
  EXPECT_TRUE(r["complete"].get<bool>());
  if (!r.contains("mechanics")) return;  // a scene without mechanics (static texture)
  std::set<std::string> keys;
  for (const auto& [k, v] : r["mechanics"].items()) keys.insert(k);
  EXPECT_EQ(keys, kMechanicsKeys);
  EXPECT_TRUE(r.contains("rigid"));
  // Bullet's substeps detect and resolve contacts together: no response stage of its own.
  EXPECT_TRUE(r["stages"].contains("mechanics.dynamics"));
  EXPECT_FALSE(r["stages"].contains("mechanics.response"));
  // The resolved scene says which engine ran.
  EXPECT_NE(read_text(out / "scene.resolved.toml").find("engine = \"rigid\""), std::string::npos);
  const auto steps = read_csv(out / "steps.csv");
  ASSERT_GE(steps.size(), 2u);
  EXPECT_EQ(steps[0].front(), "step");
  EXPECT_EQ(steps[0].size(), 15u);
  EXPECT_EQ(std::stol(steps.back()[0]), r["mechanics"]["steps"].get<long>());
  if (c.cut.frames > 0) {
    std::cout << stem.string() << ": deepest interpenetration "
              << expect_reported_penetration_is_audited(out) << " um\n";
  }
}

INSTANTIATE_TEST_SUITE_P(PaperAndExamples, RigidScene,
                         ::testing::Values(SceneCase{"paper/two_cells.toml", {35, 8, 1}},
                                           SceneCase{"paper/three_cells.toml", {26, 10, 1}},
                                           SceneCase{"examples/leaving_cell.toml"},
                                           SceneCase{"examples/one_cell.toml"},
                                           SceneCase{"examples/static_texture.toml"},
                                           SceneCase{"examples/two_cells_touching.toml"}));

Vec3 mean_of_cell(const AuditFrame& f, int cell) {
  for (const AuditBody& b : f.bodies) {
    if (b.cell == cell) return b.nodes.rowwise().mean();
  }
  ADD_FAILURE() << "no cell " << cell;
  return Vec3::Zero();
}

TEST(RigidCells, DrivenIntoEachOtherReportTheirInterpenetrationAndLag) {
  // The scene drives the cores 1 µm closer than touching by frame 10 (its comments): the FEM
  // bodies flatten, rigid ones cannot.
  const fs::path out = kWork / "touching" / "out";
  ASSERT_EQ(run("run \"" + (kSource / "scenes/examples/two_cells_touching.toml").string() +
                "\" -o \"" + out.string() + "\" --engine rigid"),
            0);
  const double deepest_reported = expect_reported_penetration_is_audited(out);
  // They stay (almost) apart…
  const Deepest d = deepest_penetration(audit_run(out));
  EXPECT_GT(d.distance_um, -0.05) << "frame " << d.frame << ", " << d.a << " / " << d.b;
  // …so each lags its trajectory by about half the 1 µm the bodies cannot give.
  const AuditFrame first = read_mesh_frame(out, 0), last = read_mesh_frame(out, 10);
  const double shift1 = (mean_of_cell(last, 1) - mean_of_cell(first, 1)).x();
  const double shift2 = (mean_of_cell(last, 2) - mean_of_cell(first, 2)).x();
  std::cout << "cores moved " << shift1 << " and " << shift2 << " um of 1.5 um; deepest "
            << "penetration reported " << deepest_reported << " um\n";
  EXPECT_LT(shift1, 1.5 - 0.4);
  EXPECT_GT(shift2, -1.5 + 0.4);
  const nlohmann::json r = read_json(out / "run.json");
  EXPECT_NEAR(r["mechanics"]["max_penetration_um"].get<double>(), deepest_reported, 0.02);
}

TEST(Compare, WritesBothRunsTheTablesPlotsAndPreview) {
  const fs::path out = kWork / "compare";
  fs::remove_all(out);
  ASSERT_EQ(run("compare \"" + (kSource / "scenes/examples/two_cells_touching.toml").string() +
                "\" -o \"" + out.string() + "\""),
            0);
  for (const char* file : {"compare.md", "compare.json", "penetration.png", "time.png",
                           "preview_10.png", "fem/run.json", "rigid/run.json"}) {
    EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
    if (fs::is_regular_file(out / file)) {
      EXPECT_GT(fs::file_size(out / file), 100u) << file;
    }
  }
  EXPECT_EQ(read_json(out / "fem" / "run.json")["engine"], "fem");
  EXPECT_EQ(read_json(out / "rigid" / "run.json")["engine"], "rigid");
  const nlohmann::json c = read_json(out / "compare.json");
  const int frames = 11;
  for (const char* engine : {"fem", "rigid"}) {
    for (const char* key :
         {"deepest_penetration_um", "mean_penetration_um", "core_lag_max_um",
          "tip_displacement_max_um", "contacts_per_step_mean", "total_force_per_step_mean_pn",
          "wall_seconds_total", "wall_seconds_mechanics"}) {
      EXPECT_TRUE(c["engines"][engine][key].is_number()) << engine << " " << key;
    }
    EXPECT_EQ(c["per_frame"][engine]["penetration_um"].size(), static_cast<std::size_t>(frames));
  }
  EXPECT_TRUE(c["ratio_fem_over_rigid"].contains("wall_seconds_total"));
  // The FEM cores follow their trajectories; the rigid cells, pressed together, lag.
  EXPECT_LT(c["engines"]["fem"]["core_lag_max_um"].get<double>(), 1e-9);
  EXPECT_GT(c["engines"]["rigid"]["core_lag_max_um"].get<double>(), 0.3);
  // Frame 0 is the same geometry in both; pressed, the masks differ.
  const auto& jaccard = c["per_frame"]["mask_jaccard"];
  ASSERT_EQ(jaccard.size(), static_cast<std::size_t>(frames));
  EXPECT_DOUBLE_EQ(jaccard[0].get<double>(), 1.0);
  EXPECT_LT(jaccard[10].get<double>(), 0.99);
  EXPECT_GT(jaccard[10].get<double>(), 0.5);
  const std::string md = read_text(out / "compare.md");
  EXPECT_NE(md.find("| measure | fem | rigid | fem/rigid |"), std::string::npos);
  // A second comparison into the same folder replaces the first; a folder of other files is
  // refused (exit code 2) and left alone.
  const fs::path other = kWork / "not_a_comparison";
  fs::create_directories(other);
  std::ofstream(other / "notes.txt") << "keep me\n";
  EXPECT_NE(run("compare \"" + (kSource / "scenes/examples/leaving_cell.toml").string() +
                "\" -o \"" + other.string() + "\" 2>/dev/null"),
            0);
  EXPECT_TRUE(fs::exists(other / "notes.txt"));
}

}  // namespace
}  // namespace filosim::test

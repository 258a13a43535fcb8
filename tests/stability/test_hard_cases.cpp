// Hard cases stay numerically stable (scenes/hard/): each scene runs end to end through the
// CLI, and its exported state, not the solver's report, is audited: the run ends normally,
// every node stays finite and within 5 µm of the domain, the deepest interpenetration (between
// cells, and within one where "self" contacts are on) stays below 0.05 µm, roots stay attached, the
// elastic energy stays finite and bounded, and projected Gauss–Seidel reaches its work limit in at
// most 5 % of the steps (each such step reported and counted). The invalid cases end with their
// documented error and write nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/process.h"
#include "pipeline/small_scene.h"
#include "scene/loader.h"
#include "support/file_contents.h"
#include "support/run_outputs.h"
#include "support/test_paths.h"

namespace filosim::test {
namespace {

namespace fs = std::filesystem;

fs::path hard_scene(const std::string& name) {
  return fs::path(::filosim::test::source_dir()) / "scenes" / "hard" / (name + ".toml");
}

// The largest value of steps.csv's column `name` (−∞ if any value is not finite).
double column_max(const fs::path& steps_csv, const std::string& name) {
  std::ifstream in(steps_csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  const auto column = std::find(header.begin(), header.end(), name) - header.begin();
  double largest = -INFINITY;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (long i = 0; i <= column && std::getline(row, cell, ','); ++i) {
    }
    const double value = std::stod(cell);
    if (!std::isfinite(value)) return -INFINITY;
    largest = std::max(largest, value);
  }
  return largest;
}

nlohmann::json run_report(const fs::path& out) {
  std::ifstream in(out / "run.json");
  return nlohmann::json::parse(in);
}

// Every node of every exported frame finite and within 5 µm of the scene's domain.
void expect_every_frame_near_the_domain(const Scene& scene, const fs::path& out) {
  const Vec3 low = scene.info.domain_min_um - Vec3::Constant(5.0);
  const Vec3 high = scene.info.domain_max_um + Vec3::Constant(5.0);
  const auto inside = [&](const Mat3X& x) {
    return x.allFinite() && (x.colwise() - low).minCoeff() >= 0 &&
           (-(x.colwise() - high)).minCoeff() >= 0;
  };
  for (const int f : mesh_frames(out)) {
    const AuditFrame frame = read_mesh_frame(out, f);
    for (const AuditBody& b : frame.bodies) EXPECT_TRUE(inside(b.nodes)) << "frame " << f;
    for (const AuditChain& c : frame.chains) EXPECT_TRUE(inside(c.nodes)) << "frame " << f;
  }
}

class HardCase : public ::testing::TestWithParam<const char*> {};

TEST_P(HardCase, RunsToTheEndFiniteBoundedAndWithoutInterpenetration) {
  const std::string name = GetParam();
  const fs::path out = fresh_folder("hard-" + name) / "out";
  const ProcessResult r = run_filosim({"run", hard_scene(name).string(), "-o", out.string()}, 600);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = run_report(out);
  EXPECT_TRUE(report["complete"].get<bool>());
  const nlohmann::json& m = report["mechanics"];

  // Every node finite and near the domain, in every exported frame.
  const Scene scene = load_scene(hard_scene(name));
  ASSERT_EQ(static_cast<int>(mesh_frames(out).size()), scene.info.frames);
  expect_every_frame_near_the_domain(scene, out);
  // Interpenetration, measured from the exported meshes: between cells, and within a cell
  // (a filopodium against its own body beyond the root) where the scene simulates "self"
  // contacts; without them nothing holds the two apart.
  double deepest = INFINITY;
  std::string where;
  for (const FrameAudit& frame : audit_run(out)) {
    for (const PairSeparation& p : frame.pairs) {
      if (p.pair_class == "self" && !scene.effects.collisions.self) continue;
      if (p.distance_um >= deepest) continue;
      deepest = p.distance_um;
      where = "frame " + std::to_string(frame.frame) + ", " + p.a + " / " + p.b;
    }
  }
  const double energy = column_max(out / "steps.csv", "elastic_energy");
  const long steps = m["steps"].get<long>();
  const long at_limit = m["steps_at_max_iterations"].get<long>();
  std::printf(
      "%s: %ld steps; smallest gap %.4f um (%s); attachment error %.2e um; PGS "
      "sweeps mean %.1f, max %d, at the limit in %ld steps; infeasible steps %ld; largest "
      "elastic energy %.4g pN um; %.1f s\n",
      name.c_str(), steps, deepest, where.c_str(), m["max_attachment_error_um"].get<double>(),
      m["pgs_iterations_mean"].get<double>(), m["pgs_iterations_max"].get<int>(), at_limit,
      m["infeasible_steps"].get<long>(), energy, report["wall_seconds"]["total"].get<double>());
  EXPECT_GT(deepest, -0.05) << where;
  EXPECT_LT(m["max_attachment_error_um"].get<double>(), 1e-3);
  EXPECT_TRUE(std::isfinite(energy));
  EXPECT_LT(energy, 1e7);  // pN·µm: all of a 10 kPa cell squashed flat is some 10⁵
  EXPECT_LE(at_limit, steps / 20);
}

INSTANTIATE_TEST_SUITE_P(Scenes, HardCase,
                         ::testing::Values("squashed_cells", "stiff_filopodium", "large_time_step",
                                           "crowded_ring", "parallel_filopodia", "short_segments",
                                           "stubby_filopodium", "sliver_mesh",
                                           "pinned_self_contact", "pinned_off_centre",
                                           "swinging_filopodium"),
                         [](const auto& info) { return std::string(info.param); });

TEST(HardCaseInput, ACoreThatTakesEveryNodeIsAClearError) {
  const fs::path out = fresh_folder("hard-core") / "out";
  const ProcessResult r =
      run_filosim({"run", hard_scene("core_everywhere").string(), "-o", out.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("core_everywhere.toml:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("trajectory.core_radius"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("takes in the whole body"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// A filopodium trapped between a wall and a driven core (scenes/hard/trapped_filopodium.toml):
// once the two close to less than its diameter, no forces a cell can exert meet the
// constraints. As the scene says (solver.on_infeasible = "stop"), the run ends there with exit
// code 1 and a message naming both cells and the force limit, keeping every frame written.
TEST(HardCaseTrapped, StopsNamingBothCellsAndKeepsTheFramesWritten) {
  const fs::path out = fresh_folder("hard-trapped-stop") / "out";
  const ProcessResult r =
      run_filosim({"run", hard_scene("trapped_filopodium").string(), "-o", out.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  for (const char* part : {"cell-1", "cell-2", "max_contact_force", "on_infeasible = \"stop\""}) {
    EXPECT_NE(r.err.find(part), std::string::npos) << part << " in " << r.err;
  }
  const nlohmann::json report = run_report(out);
  EXPECT_FALSE(report["complete"].get<bool>());
  EXPECT_NE(report["error"].get<std::string>().find("cannot all be met"), std::string::npos);
  const long steps = report["mechanics"]["steps"].get<long>();
  EXPECT_GT(steps, 100);  // the trap closes late in the run, not at its start
  const std::vector<int> frames = mesh_frames(out);
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(frames.back(), static_cast<int>(steps / 10));  // every finished frame, 10 steps each
  expect_every_frame_near_the_domain(load_scene(hard_scene("trapped_filopodium")), out);
}

// The same trap with solver.on_infeasible = "continue": the run goes on with its forces capped
// at solver.max_contact_force, so the filopodium is crushed into the surfaces rather than
// thrown out of the domain (before the cap: 1e9 pN in one step, then a node 21 µm away), and
// every such step is counted. The run ends at frame 16, when the core stops (step 160): what
// the crushed filopodium does once the trap opens is chaotic, and builds that differ in the
// last bits gave a spring-back of 2.1–8 µm in one step, beyond the motion guard or not. Up to
// frame 16 six such builds all completed with 13 of 160 steps infeasible and the roots
// stretched by 0.02–1.95 µm (capped root rows give way too).
TEST(HardCaseTrapped, ContinuesWithCappedForcesAndCountsTheSteps) {
  const fs::path dir = fresh_folder("hard-trapped-continue");
  std::string scene = file_contents(hard_scene("trapped_filopodium"));
  const std::string stop = "\non_infeasible = \"stop\"";  // the key, not the comment
  scene.replace(scene.find(stop), stop.size(), "\non_infeasible = \"continue\"");
  const std::string frames = "\nframes = 21";
  scene.replace(scene.find(frames), frames.size(), "\nframes = 17");
  const fs::path out = dir / "out";
  const ProcessResult r =
      run_filosim({"run", write_text(dir, "scene.toml", scene).string(), "-o", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("capped at solver.max_contact_force"), std::string::npos) << r.err;
  const nlohmann::json report = run_report(out);
  EXPECT_TRUE(report["complete"].get<bool>());
  const nlohmann::json& m = report["mechanics"];
  const long infeasible = m["infeasible_steps"].get<long>();
  EXPECT_GT(infeasible, 0);
  EXPECT_LT(infeasible, m["steps"].get<long>() / 2);  // only once the trap has closed
  expect_every_frame_near_the_domain(load_scene(hard_scene("trapped_filopodium")), out);
  EXPECT_LT(m["max_attachment_error_um"].get<double>(), 3.0);  // half the filopodium's length
  EXPECT_LT(column_max(out / "steps.csv", "total_normal_force_pN"), 1e8);
  EXPECT_LT(column_max(out / "steps.csv", "elastic_energy"), 1e7);
  std::printf("trapped, continued: %ld of %ld steps infeasible, attachment error %.3f um\n",
              infeasible, m["steps"].get<long>(), m["max_attachment_error_um"].get<double>());
}

// The trap with its filopodium lightened, as filopodia are by default: with so little inertia,
// once the surfaces close it is squeezed out sideways, by micrometres in one step (4.7 and
// 14.1 µm at steps 150 and 152 in builds that differ in the last bits, 7.8 µm at step 151 with
// every contact row in the problem), farther than contacts linearised over one step can follow,
// or the solver finds no forces within solver.max_contact_force for that step (step 149 when the
// whole problem is solved from the forces of the problem without its far rows,
// solver.defer_margin): the step is nearly singular, and which of the two its solver's path
// meets first is not a property of the scene. Either way the run stops
// with exit code 1, saying why (the motion guard names the filopodium and the bound, the
// infeasible step both cells and the force limit), and keeps every frame written.
TEST(HardCaseTrapped, ALightenedFilopodiumSqueezedStopsTheRunSayingWhy) {
  const fs::path dir = fresh_folder("hard-trapped-light");
  std::string scene = file_contents(hard_scene("trapped_filopodium"));
  const std::string whole = "\nfilopodium_min_damping_ratio = 0";
  scene.replace(scene.find(whole), whole.size(), "\nfilopodium_min_damping_ratio = 2");
  const fs::path out = dir / "out";
  const ProcessResult r =
      run_filosim({"run", write_text(dir, "scene.toml", scene).string(), "-o", out.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const bool guarded = r.err.find("solver.max_step_motion") != std::string::npos;
  const std::vector<const char*> why =
      guarded ? std::vector<const char*>{"cell1.fil1", "solver.max_step_motion"}
              : std::vector<const char*>{"cannot all be met", "cell 1", "cell 2",
                                         "solver.max_contact_force"};
  for (const char* part : why) {
    EXPECT_NE(r.err.find(part), std::string::npos) << part << " in " << r.err;
  }
  const nlohmann::json report = run_report(out);
  EXPECT_FALSE(report["complete"].get<bool>());
  const long steps = report["mechanics"]["steps"].get<long>();
  EXPECT_GT(steps, 100);  // only once the trap has closed
  const std::vector<int> frames = mesh_frames(out);
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(frames.back(), static_cast<int>(steps / 10));
  expect_every_frame_near_the_domain(load_scene(hard_scene("trapped_filopodium")), out);
}

// A lightened filopodium's contacts are the pairs held at the step's start; the steps that move
// it farther than the alarm distance (less the gap kept), where a contact could be missed until
// the next step, are said once and counted. The swinging filopodium's first steps do (0.72 µm
// in the first), its settling ones do not.
TEST(HardCaseSwinging, SaysAndCountsTheStepsThatMoveALightenedFilopodiumBeyondItsContacts) {
  const fs::path out = fresh_folder("hard-swinging-fast") / "out";
  const ProcessResult r =
      run_filosim({"run", hard_scene("swinging_filopodium").string(), "-o", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* part :
       {"step 1: cell1.fil1", "solver.alarm_distance", "fast_filopodium_steps"}) {
    EXPECT_NE(r.err.find(part), std::string::npos) << part << " in " << r.err;
  }
  const nlohmann::json report = run_report(out);
  const nlohmann::json& m = report["mechanics"];
  const long fast = m["fast_filopodium_steps"].get<long>();
  EXPECT_GE(fast, 1);
  EXPECT_LT(fast, m["steps"].get<long>() / 10);
}

// The same for a mesh body, whose extent the loader does not know: the error comes once the
// body is built, still before anything is written.
TEST(HardCaseInput, AMeshBodysCoreThatTakesEveryNodeIsAClearError) {
  const fs::path dir = fresh_folder("hard-mesh-core");
  std::ifstream base(hard_scene("sliver_mesh"));
  std::stringstream text;
  text << base.rdbuf();
  std::string scene = text.str();
  const std::string file = "file = \"sliver_ball.vtu\"";
  scene.replace(
      scene.find(file), file.size(),
      "file = \"" + (hard_scene("sliver_mesh").parent_path() / "sliver_ball.vtu").string() + "\"");
  const std::string waypoints = "trajectory = { waypoints = [ { frame = 20, position = [\"4.2 um\"";
  scene.replace(scene.find(waypoints), 14, "trajectory = { core_radius = \"5 um\", ");
  const fs::path out = dir / "out";
  const ProcessResult r =
      run_filosim({"run", write_text(dir, "scene.toml", scene).string(), "-o", out.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("takes in every node"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cell[1]"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace filosim::test

// run.json has every key docs/outputs.md lists, with the right types and the run's figures;
// steps.csv has exactly docs/outputs.md's columns; a run gives byte-identical results for any
// thread count.
#include <gtest/gtest.h>

#include <regex>

#include "common/version.h"
#include "io/sha256.h"
#include "run_outputs.h"

namespace filosim::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

SmallScene two_touching_cells() {
  SmallScene s;
  s.cells = 2;
  s.frames = 3;
  s.steps_per_frame = 3;
  s.collisions = R"(["body-body", "body-filopodium", "filopodium-filopodium", "self"])";
  s.optics = R"(["blur", "illumination", "background", "shot-noise", "dark-current",
                 "readout-noise"])";
  return s;
}

// Each key of `object` named in `names` exists and satisfies `is`.
void expect_keys(const Json& object, std::initializer_list<const char*> names,
                 bool (Json::*is)() const, const std::string& where) {
  for (const char* name : names) {
    ASSERT_TRUE(object.contains(name)) << where << " lacks " << name;
    EXPECT_TRUE((object[name].*is)()) << where << "." << name << " = " << object[name];
  }
}

void expect_vector3(const Json& v, const Vec3i& expected, const std::string& where) {
  ASSERT_TRUE(v.is_array() && v.size() == 3) << where << " = " << v;
  EXPECT_EQ(Vec3i(v[0].get<int>(), v[1].get<int>(), v[2].get<int>()), expected) << where;
}

TEST(RunReport, HoldsEveryKeyOfTheContractWithItsType) {
  const FinishedRun run = run_small_scene("report-keys", two_touching_cells(), 2);
  const Json r = read_json(run.out / "run.json");

  EXPECT_EQ(r["version"], std::string(version()));
  EXPECT_EQ(r["scene"]["path"], run.scene_file.string());
  EXPECT_EQ(r["scene"]["sha256"], sha256_of_file(run.scene_file));
  EXPECT_TRUE(
      std::regex_match(r["scene"]["sha256"].get<std::string>(), std::regex("[0-9a-f]{64}")));
  EXPECT_EQ(r["seed"], 4);
  EXPECT_EQ(r["threads"], 2);
  EXPECT_EQ(r["engine"], "fem");
  EXPECT_EQ(r["complete"], true);
  EXPECT_EQ(r["frames_written"], 3);
  expect_keys(r["provenance"],
              {"compiler", "bullet", "eigen", "cholmod", "blas", "fftw", "libtiff", "cpu",
               "instruction_set"},
              &Json::is_string, "provenance");
  for (const auto& [k, v] : r["provenance"].items())
    EXPECT_FALSE(v.get<std::string>().empty()) << k;

  const Json& e = r["effects"];
  expect_keys(e, {"mechanics", "filopodia", "tip_forces", "texture"}, &Json::is_boolean, "effects");
  EXPECT_EQ(e["collisions"],
            Json({"body-body", "body-filopodium", "filopodium-filopodium", "self"}));
  EXPECT_EQ(e["optics"].size(), 6u);

  ASSERT_TRUE(r["stages"].is_object());
  for (const auto& [name, s] : r["stages"].items()) {
    EXPECT_TRUE(s["calls"].is_number_integer()) << name;
    EXPECT_TRUE(s["seconds"].is_number()) << name;
  }

  ASSERT_EQ(r["mesh"]["cells"].size(), 2u);
  for (const Json& c : r["mesh"]["cells"]) {
    expect_keys(c, {"tets", "nodes", "surface_triangles", "core_nodes", "mass_floored_nodes"},
                &Json::is_number_integer, "mesh.cells[]");
    expect_keys(c, {"min_dihedral_deg", "max_radius_edge_ratio"}, &Json::is_number, "mesh.cells[]");
    EXPECT_GT(c["tets"].get<int>(), 0);
    EXPECT_GT(c["core_nodes"].get<int>(), 0);
  }
  ASSERT_EQ(r["mesh"]["filopodia"].size(), 4u);
  for (const Json& f : r["mesh"]["filopodia"]) {
    expect_keys(f, {"nodes"}, &Json::is_number_integer, "mesh.filopodia[]");
    EXPECT_GE(f["nodes"].get<int>(), 2);
  }

  const Json& m = r["mechanics"];
  expect_keys(m,
              {"steps", "contacts_total", "pgs_iterations_max", "steps_at_max_iterations",
               "fast_filopodium_steps", "infeasible_steps", "epa_contacts"},
              &Json::is_number_integer, "mechanics");
  expect_keys(m, {"max_penetration_um", "max_attachment_error_um", "pgs_iterations_mean"},
              &Json::is_number, "mechanics");
  EXPECT_EQ(m["steps"], 6);

  ASSERT_EQ(r["texture"]["particles"].size(), 2u);
  for (const Json& p : r["texture"]["particles"]) {
    EXPECT_TRUE(p["cell"].is_number_integer());
    EXPECT_GT(p["total"].get<long>(), 0);
  }
  const Json& i = r["images"];
  expect_vector3(i["frame_size"], Vec3i(kSizeX, kSizeY, kSizeZ), "images.frame_size");
  expect_vector3(i["phantom_size"], Vec3i(2 * kSizeX, 2 * kSizeY, 2 * kSizeZ),
                 "images.phantom_size");
  ASSERT_TRUE(i["snr_frame0"].is_number()) << i;
  EXPECT_GT(i["snr_frame0"].get<double>(), 0.0);
  EXPECT_TRUE(i["mask_tie_voxels"].is_number_integer());

  const Json& w = r["wall_seconds"];
  expect_keys(w, {"total", "geometry", "mechanics", "texture", "optics", "output"},
              &Json::is_number, "wall_seconds");
  double phases = 0.0;
  for (const char* p : {"geometry", "mechanics", "texture", "optics", "output"}) {
    EXPECT_GT(w[p].get<double>(), 0.0) << p;
    phases += w[p].get<double>();
  }
  EXPECT_LE(phases, w["total"].get<double>());
}

// The SNR of frame 0 is reported even when the masks are not written.
TEST(RunReport, SignalToNoiseWithoutLabels) {
  SmallScene s;
  s.labels = false;
  s.optics = R"(["background", "shot-noise"])";
  const FinishedRun run = run_small_scene("report-snr", s);
  const Json r = read_json(run.out / "run.json");
  ASSERT_TRUE(r["images"]["snr_frame0"].is_number()) << r["images"];
  EXPECT_GT(r["images"]["snr_frame0"].get<double>(), 0.0);
}

TEST(StepsCsv, HasTheContractsColumnsAndOneRowPerStep) {
  const FinishedRun run = run_small_scene("steps-csv", two_touching_cells());
  const auto rows = read_csv(run.out / "steps.csv");
  const std::vector<std::string> columns = {"step",
                                            "frame",
                                            "time_s",
                                            "contacts",
                                            "equality_rows",
                                            "pgs_iterations",
                                            "pgs_residual",
                                            "max_penetration_um",
                                            "max_attachment_error_um",
                                            "total_normal_force_pN",
                                            "kinetic_energy",
                                            "elastic_energy",
                                            "ms_dynamics",
                                            "ms_detection",
                                            "ms_response"};
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], columns);
  ASSERT_EQ(rows.size(), 7u);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), columns.size()) << "row " << k;
    EXPECT_EQ(std::stol(rows[k][0]), static_cast<long>(k));
    EXPECT_EQ(std::stoi(rows[k][1]), static_cast<int>((k + 2) / 3)) << "ceil(step / 3)";
    EXPECT_NEAR(std::stod(rows[k][2]), 0.01 * static_cast<double>(k), 1e-12);
    EXPECT_EQ(std::stoi(rows[k][4]), 4 * 6) << "4 clamped roots of 6 rows";
  }
}

// contacts.csv: one row per frame and pair, naming the components as docs/outputs.md says.
TEST(ContactsCsv, NamesTheComponentsAndTheFrame) {
  SmallScene s = two_touching_cells();
  const FinishedRun run = run_small_scene("contacts-csv", s);
  const auto rows = read_csv(run.out / "contacts.csv");
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], (std::vector<std::string>{"frame", "class", "a", "b", "rows", "total_force_pN",
                                               "min_gap_um"}));
  const std::regex component(R"(cell[12](\.fil[1-4])?)");
  const std::set<std::string> classes = {"body-body", "body-filopodium", "filopodium-filopodium",
                                         "self"};
  for (std::size_t k = 1; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), 7u);
    const int frame = std::stoi(rows[k][0]);
    EXPECT_GE(frame, 1);
    EXPECT_LE(frame, 2);
    EXPECT_TRUE(classes.count(rows[k][1])) << rows[k][1];
    EXPECT_TRUE(std::regex_match(rows[k][2], component)) << rows[k][2];
    EXPECT_TRUE(std::regex_match(rows[k][3], component)) << rows[k][3];
    EXPECT_GE(std::stoi(rows[k][4]), 1);
    EXPECT_LE(std::stod(rows[k][6]), run.scene.solver.alarm_distance_um);
  }
}

std::string without_timing_columns(const fs::path& steps_csv) {
  std::string out;
  for (const auto& row : read_csv(steps_csv)) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c < 12) out += row[c] + ",";  // ms_dynamics, ms_detection, ms_response are times
    }
    out += "\n";
  }
  return out;
}

// Every file but run.json (times, thread count) and steps.csv's timing columns is the same,
// byte for byte: frames, masks, phantom, meshes, previews, tracks, contacts, filopodia.json.
TEST(Determinism, ByteIdenticalForOneAndTwoThreads) {
  SmallScene s = two_touching_cells();
  s.phantom = true;
  s.meshes = true;
  s.contacts = true;
  const FinishedRun one = run_small_scene("threads-1", s, 1);
  const FinishedRun two = run_small_scene("threads-2", s, 2);
  std::set<std::string> files_one, files_two;
  for (const auto& e : fs::recursive_directory_iterator(two.out)) {
    if (e.is_regular_file()) files_two.insert(fs::relative(e.path(), two.out).generic_string());
  }
  int tiffs = 0;
  for (const auto& e : fs::recursive_directory_iterator(one.out)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), one.out).generic_string();
    files_one.insert(rel);
    if (rel == "run.json" || rel == "steps.csv") continue;
    EXPECT_TRUE(read_text(e.path()) == read_text(two.out / rel)) << rel << " differs";
    if (e.path().extension() == ".tif") ++tiffs;
  }
  EXPECT_EQ(files_one, files_two);
  EXPECT_EQ(tiffs, 5 * 3);  // frames, man_seg, man_track, fil, phantom
  EXPECT_EQ(without_timing_columns(one.out / "steps.csv"),
            without_timing_columns(two.out / "steps.csv"));
  EXPECT_EQ(read_json(one.out / "run.json")["threads"], 1);
  EXPECT_EQ(read_json(two.out / "run.json")["threads"], 2);
}

}  // namespace
}  // namespace filosim::test

// Scenes with effects switched off build exactly the planned stages (run.json "stages" lists
// exactly plan_stages(), each called as often as docs/outputs.md says), and write exactly the
// files docs/outputs.md lists for them: every one of them, and no other.
#include <gtest/gtest.h>

#include <functional>
#include <ostream>

#include "pipeline/stage_plan.h"
#include "run_outputs.h"

namespace filosim::test {
namespace {

namespace fs = std::filesystem;

struct Variant {
  const char* name;
  SmallScene scene;
  std::vector<std::string> built;   ///< stated here, not taken from plan_stages()
  std::vector<std::string> absent;  ///< likewise
};

void PrintTo(const Variant& v, std::ostream* os) { *os << v.name; }

SmallScene with(const std::function<void(SmallScene&)>& edit) {
  SmallScene s;
  edit(s);
  return s;
}

const char* kAllCollisions = R"(["body-body", "body-filopodium", "filopodium-filopodium", "self"])";

std::vector<Variant> variants() {
  return {
      {"mechanics_off",
       with([](SmallScene& s) { s.mechanics = false; }),
       {"geometry", "texture", "phantom", "optics.camera", "output.images", "output.labels"},
       {"mechanics.dynamics", "mechanics.detection", "mechanics.response"}},
      {"no_collisions",
       with([](SmallScene& s) { s.collisions = "[]"; }),
       {"mechanics.dynamics", "mechanics.response"},
       {"mechanics.detection", "output.contacts"}},
      {"no_filopodia",
       with([](SmallScene& s) { s.filopodia_effect = false; }),
       {"mechanics.dynamics"},
       {"mechanics.detection", "mechanics.response"}},
      {"no_filopodia_no_images",
       with([](SmallScene& s) {
         s.filopodia = 0;
         s.images = false;
       }),
       {"output.labels", "output.previews"},
       {"texture", "phantom", "optics.camera", "output.images", "mechanics.response"}},
      {"texture_off",
       with([](SmallScene& s) {
         s.texture = false;
         s.images = false;
       }),
       {"output.labels", "output.previews"},
       {"texture", "phantom", "optics.camera", "output.images"}},
      {"no_optics_meshes",
       with([](SmallScene& s) {
         s.optics = "[]";
         s.meshes = true;
       }),
       {"optics.camera", "output.images", "output.meshes"},
       {"optics.blur", "optics.illumination"}},
      {"images_off_phantom_on",
       with([](SmallScene& s) {
         s.images = false;
         s.phantom = true;
       }),
       {"texture", "phantom", "output.phantom", "output.previews"},
       {"optics.camera", "output.images"}},
      {"labels_off",
       with([](SmallScene& s) { s.labels = false; }),
       {"output.images"},
       {"output.labels"}},
      {"only_labels_no_previews",
       with([](SmallScene& s) {
         s.texture = false;
         s.images = false;
         s.previews = false;
       }),
       {"output.labels"},
       {"texture", "phantom", "output.images", "output.previews"}},
      {"no_voxel_grid_previews_on",
       with([](SmallScene& s) {
         // Labels without a grid write tracks and filopodia.json only; previews have nothing.
         s.texture = false;
         s.images = false;
         s.voxel_grid = false;
       }),
       {"output.labels"},
       {"texture", "output.previews"}},
      {"contacts_without_collisions",
       with([](SmallScene& s) { s.contacts = true; }),
       {},
       {"mechanics.detection", "output.contacts"}},
      {"contacts_self_only",
       with([](SmallScene& s) {
         s.collisions = R"(["self"])";
         s.contacts = true;
         s.images = false;
         s.texture = false;
       }),
       {"mechanics.detection", "mechanics.response", "output.contacts"},
       {"texture", "output.images"}},
      {"everything",
       with([](SmallScene& s) {
         s.cells = 2;
         s.collisions = kAllCollisions;
         s.optics = R"(["blur", "illumination", "background", "shot-noise", "dark-current",
                        "readout-noise"])";
         s.meshes = true;
         s.phantom = true;
         s.contacts = true;
       }),
       {"mechanics.detection", "optics.blur", "optics.illumination", "output.meshes",
        "output.phantom", "output.contacts", "output.previews"},
       {}},
  };
}

std::set<std::string> keys(const nlohmann::json& object) {
  std::set<std::string> k;
  for (const auto& [key, value] : object.items()) k.insert(key);
  return k;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

// A finer split of a planned stage ("optics.camera.integration" below "optics.camera") may be
// listed too (docs/outputs.md); anything else must be planned, and everything planned is listed.
void expect_planned_stages(const FinishedRun& run, const nlohmann::json& report) {
  const std::vector<std::string> plan = plan_stages(run.scene);
  const std::set<std::string> planned(plan.begin(), plan.end());
  const std::set<std::string> listed = keys(report["stages"]);
  for (const std::string& p : planned) EXPECT_TRUE(listed.count(p)) << "missing stage " << p;
  for (const std::string& l : listed) {
    const bool finer = std::any_of(planned.begin(), planned.end(),
                                   [&](const std::string& p) { return starts_with(l, p + "."); });
    EXPECT_TRUE(planned.count(l) || finer) << "unplanned stage " << l;
  }
  const int frames = run.scene.info.frames;
  const long steps = static_cast<long>(frames - 1) * run.scene.info.steps_per_frame;
  for (const std::string& name : planned) {
    // Per-frame stages run once per frame, the mechanics once per step, output.contacts once
    // per frame after the first (frame 0 follows no step).
    long calls = frames;
    if (name == "geometry" || name == "output.previews") calls = 1;
    if (starts_with(name, "mechanics.")) calls = steps;
    if (name == "output.contacts") calls = frames - 1;
    const nlohmann::json& s = report["stages"][name];
    EXPECT_EQ(s["calls"].get<long>(), calls) << name;
    EXPECT_GE(s["seconds"].get<double>(), 0.0) << name;
  }
}

// wall_seconds has every phase; a phase none of whose stages was built took no time.
void expect_phases(const FinishedRun& run, const nlohmann::json& report) {
  const std::vector<std::string> plan = plan_stages(run.scene);
  const nlohmann::json& w = report["wall_seconds"];
  const std::vector<std::pair<const char*, const char*>> phases = {{"geometry", "geometry"},
                                                                   {"mechanics", "mechanics."},
                                                                   {"texture", "texture"},
                                                                   {"optics", "optics."},
                                                                   {"output", "output."}};
  for (const auto& [phase, prefix] : phases) {
    ASSERT_TRUE(w.contains(phase) && w[phase].is_number()) << phase << " in " << w;
    const bool built = std::any_of(plan.begin(), plan.end(),
                                   [&](const std::string& s) { return starts_with(s, prefix); });
    if (!built) {
      EXPECT_EQ(w[phase].get<double>(), 0.0) << phase;
    }
  }
  EXPECT_GT(w["total"].get<double>(), 0.0);
}

std::string number(int frame, int frames) {
  char n[16];
  std::snprintf(n, sizeof n, frames > 1000 ? "%04d" : "%03d", frame);
  return n;
}

// docs/outputs.md's folder listing, for this scene.
std::set<std::string> documented_files(const Scene& s) {
  const OutputSpec& o = s.output;
  const int frames = s.info.frames;
  const bool collisions = s.effects.mechanics && s.effects.collisions.any();
  const bool masks = scene_writes_masks(s), filopodia = scene_has_filopodia(s);
  const std::string seq = o.sequence + "/", gt = o.sequence + "_GT/";
  std::set<std::string> f = {".filosim", "scene.resolved.toml", "run.json"};
  if (s.effects.mechanics) f.insert("steps.csv");
  if (collisions) f.insert("contacts.csv");
  if (o.labels) f.insert("tracks.csv");
  if (o.labels && filopodia) f.insert(gt + "FIL/filopodia.json");
  if (masks) f.insert(gt + "TRA/man_track.txt");
  if (o.meshes) f.insert("meshes/cells.pvd");
  for (int k = 0; k < frames; ++k) {
    const std::string n = number(k, frames);
    if (o.images) f.insert(seq + "t" + n + ".tif");
    if (masks) {
      f.insert(gt + "SEG/man_seg" + n + ".tif");
      f.insert(gt + "TRA/man_track" + n + ".tif");
      if (filopodia) f.insert(gt + "FIL/fil" + n + ".tif");
    }
    if (o.phantom) f.insert("phantom/p" + n + ".tif");
    if (o.meshes) f.insert("meshes/cells_" + n + ".vtu");
    if (o.meshes && filopodia) f.insert("meshes/filopodia_" + n + ".vtp");
    if (o.contacts && collisions && k > 0) f.insert("meshes/contacts_" + n + ".vtk");
  }
  if (o.previews) {
    std::vector<std::string> sets;
    if (o.images) sets.push_back("");
    if (masks) sets.push_back("labels_");
    if (masks && filopodia) sets.push_back("filopodia_");
    for (const std::string& prefix : sets) {
      f.insert("previews/" + prefix + "mip.png");
      for (int k : {0, (frames - 1) / 2, frames - 1}) {
        f.insert("previews/" + prefix + "orthoslices_" + number(k, frames) + ".png");
      }
    }
  }
  return f;
}

std::set<std::string> files_under(const fs::path& out) {
  std::set<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (e.is_regular_file()) files.insert(fs::relative(e.path(), out).generic_string());
  }
  return files;
}

class StagesOfARun : public ::testing::TestWithParam<Variant> {};

TEST_P(StagesOfARun, AreExactlyThePlannedOnesAndWriteOnlyWhatIsCalledFor) {
  const FinishedRun run =
      run_small_scene(std::string("stages-") + GetParam().name, GetParam().scene);
  const nlohmann::json report = read_json(run.out / "run.json");
  EXPECT_EQ(report["complete"], true);
  for (const std::string& b : GetParam().built) EXPECT_TRUE(report["stages"].contains(b)) << b;
  for (const std::string& a : GetParam().absent) EXPECT_FALSE(report["stages"].contains(a)) << a;
  expect_planned_stages(run, report);
  expect_phases(run, report);
  EXPECT_EQ(files_under(run.out), documented_files(run.scene));
}

INSTANTIATE_TEST_SUITE_P(Variants, StagesOfARun, ::testing::ValuesIn(variants()),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace filosim::test

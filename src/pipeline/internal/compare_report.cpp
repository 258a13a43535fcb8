#include "pipeline/internal/compare_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace filosim::pipeline_internal {
namespace {

// The rows of the table, in order: key in compare.json, what the page calls it.
struct Row {
  const char* key;
  const char* label;
};
constexpr Row kRows[] = {
    {"deepest_penetration_um", "deepest interpenetration [µm]"},
    {"mean_penetration_um", "mean interpenetration (per-frame deepest, mean over frames) [µm]"},
    {"reported_max_penetration_um", "max_penetration_um the engine reports (run.json) [µm]"},
    {"core_lag_max_um", "core lag from the trajectory, largest [µm]"},
    {"core_lag_mean_um", "core lag, mean over frames of the largest [µm]"},
    {"tip_displacement_max_um", "filopodium tip displacement, largest [µm]"},
    {"tip_displacement_mean_um", "filopodium tip displacement, mean [µm]"},
    {"contacts_per_step_mean", "contacts per step, mean"},
    {"total_force_per_step_mean_pn", "total normal force per step, mean [pN]"},
    {"wall_seconds_total", "wall time, total [s]"},
    {"wall_seconds_geometry", "wall time, geometry [s]"},
    {"wall_seconds_mechanics", "wall time, mechanics [s]"},
    {"wall_seconds_texture", "wall time, texture [s]"},
    {"wall_seconds_optics", "wall time, optics [s]"},
    {"wall_seconds_output", "wall time, output [s]"},
};

nlohmann::json summary(const EngineRun& e) {
  const auto& frames = e.figures->frames();
  double deepest = 0.0, mean_pen = 0.0, lag_max = 0.0, lag_mean = 0.0, tip_max = 0.0,
         tip_mean = 0.0, contacts = 0.0, force = 0.0;
  int stepped = 0;
  for (const FrameFigures& f : frames) {
    deepest = std::max(deepest, f.penetration_um);
    mean_pen += f.penetration_um;
    lag_max = std::max(lag_max, f.core_lag_um);
    lag_mean += f.core_lag_um;
    tip_max = std::max(tip_max, f.tip_max_um);
    tip_mean += f.tip_mean_um;
    if (f.frame > 0) {
      contacts += f.contacts_mean;
      force += f.force_mean_pn;
      ++stepped;
    }
  }
  const double n = std::max<std::size_t>(frames.size(), 1);
  nlohmann::json s = {{"deepest_penetration_um", deepest},
                      {"mean_penetration_um", mean_pen / n},
                      {"core_lag_max_um", lag_max},
                      {"core_lag_mean_um", lag_mean / n},
                      {"tip_displacement_max_um", tip_max},
                      {"tip_displacement_mean_um", tip_mean / n},
                      {"contacts_per_step_mean", stepped ? contacts / stepped : 0.0},
                      {"total_force_per_step_mean_pn", stepped ? force / stepped : 0.0}};
  s["reported_max_penetration_um"] =
      e.run.contains("mechanics") ? e.run["mechanics"]["max_penetration_um"] : nlohmann::json();
  for (const char* phase : {"total", "geometry", "mechanics", "texture", "optics", "output"}) {
    s[std::string("wall_seconds_") + phase] = e.run["wall_seconds"][phase];
  }
  return s;
}

nlohmann::json series(const EngineRun& e) {
  nlohmann::json s = nlohmann::json::object();
  for (const char* key : {"penetration_um", "core_lag_um", "tip_mean_um", "tip_max_um",
                          "contacts_mean", "force_mean_pn", "wall_s", "mechanics_ms"}) {
    s[key] = nlohmann::json::array();
  }
  for (const FrameFigures& f : e.figures->frames()) {
    s["penetration_um"].push_back(f.penetration_um);
    s["core_lag_um"].push_back(f.core_lag_um);
    s["tip_mean_um"].push_back(f.tip_mean_um);
    s["tip_max_um"].push_back(f.tip_max_um);
    s["contacts_mean"].push_back(f.contacts_mean);
    s["force_mean_pn"].push_back(f.force_mean_pn);
    s["wall_s"].push_back(f.wall_s);
    s["mechanics_ms"].push_back(f.mechanics_ms);
  }
  return s;
}

std::string cell(const nlohmann::json& v) {
  if (!v.is_number()) return "—";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v.get<double>());
  return buffer;
}

}  // namespace

nlohmann::json compare_json(const Scene& scene, const EngineRun& fem, const EngineRun& rigid) {
  nlohmann::json out;
  out["scene"] = {{"path", scene.source_file}, {"name", scene.info.name}};
  out["frames"] = scene.info.frames;
  out["engines"] = {{"fem", summary(fem)}, {"rigid", summary(rigid)}};
  nlohmann::json ratio = nlohmann::json::object();
  for (const auto& [key, f] : out["engines"]["fem"].items()) {
    const nlohmann::json& r = out["engines"]["rigid"][key];
    // A ratio only where both are numbers and the rigid one is not zero.
    ratio[key] = f.is_number() && r.is_number() && r.get<double>() != 0.0
                     ? nlohmann::json(f.get<double>() / r.get<double>())
                     : nlohmann::json();
  }
  out["ratio_fem_over_rigid"] = ratio;
  nlohmann::json frames = nlohmann::json::array(), jaccard = nlohmann::json::array();
  double jaccard_sum = 0.0, jaccard_min = 1.0;
  int jaccard_n = 0, jaccard_min_frame = -1;
  for (const FrameFigures& f : rigid.figures->frames()) {
    frames.push_back(f.frame);
    jaccard.push_back(f.jaccard ? nlohmann::json(*f.jaccard) : nlohmann::json());
    if (f.jaccard) {
      jaccard_sum += *f.jaccard;
      ++jaccard_n;
      if (*f.jaccard <= jaccard_min) jaccard_min = *f.jaccard, jaccard_min_frame = f.frame;
    }
  }
  out["mask_jaccard"] = jaccard_n ? nlohmann::json{{"mean", jaccard_sum / jaccard_n},
                                                   {"min", jaccard_min},
                                                   {"min_frame", jaccard_min_frame}}
                                  : nlohmann::json();
  out["per_frame"] = {
      {"frame", frames}, {"fem", series(fem)}, {"rigid", series(rigid)}, {"mask_jaccard", jaccard}};
  return out;
}

std::string compare_markdown(const nlohmann::json& c, int preview_frame) {
  std::ostringstream md;
  md << "# filosim compare: " << c["scene"]["name"].get<std::string>() << "\n\n"
     << "Scene `" << c["scene"]["path"].get<std::string>() << "`, " << c["frames"]
     << " frames. The two runs are complete output folders: `fem/` (solver.engine = \"fem\") and "
        "`rigid/` (solver.engine = \"rigid\", Bullet's rigid-body dynamics).\n\n"
     << "| measure | fem | rigid | fem/rigid |\n|---|---|---|---|\n";
  const nlohmann::json& fem = c["engines"]["fem"];
  const nlohmann::json& rigid = c["engines"]["rigid"];
  for (const Row& r : kRows) {
    md << "| " << r.label << " | " << cell(fem[r.key]) << " | " << cell(rigid[r.key]) << " | "
       << cell(c["ratio_fem_over_rigid"][r.key]) << " |\n";
  }
  if (c["mask_jaccard"].is_object()) {
    md << "| cell masks, Jaccard index fem vs rigid: mean over frames | "
       << cell(c["mask_jaccard"]["mean"]) << " | | |\n"
       << "| cell masks, Jaccard index: smallest (frame " << c["mask_jaccard"]["min_frame"]
       << ") | " << cell(c["mask_jaccard"]["min"]) << " | | |\n";
  }
  md << "\nHow each figure is measured, the same way for both engines, on the frames the outputs "
        "are made from:\n\n"
        "- *Interpenetration*: filosim's proximity detection (the FEM engine's own, "
        "collision/scene_proximity.h) on the frame's meshes and filopodium centrelines, for the "
        "scene's collision classes; a frame's figure is its most negative surface-to-surface "
        "gap, 0 when nothing interpenetrates.\n"
        "- *Core lag*: distance of the centroid of each cell's core nodes (the FEM engine's core, "
        "trajectory.core_radius) from where its trajectory puts it; the largest over the cells. "
        "The FEM core is kinematic (0 up to rounding); a rigid cell is slowed by its contacts.\n"
        "- *Tip displacement*: distance of each filopodium's tip from its rest position carried "
        "along by the shift of its cell's core: bending by tip forces and contacts.\n"
        "- *Contacts, force*: the engines' own step records (steps.csv): FEM contact rows and "
        "their λ/h; rigid: Bullet's contact points and their impulses per substep. A rigid "
        "cell's trajectory drive asks for whatever force stops it, so rigid body-body forces "
        "measure the drive, not a material (docs/architecture.md, \"Rigid baseline\").\n"
        "- *Wall time*: each run's run.json `wall_seconds`.\n"
        "- *Jaccard index*: per frame, voxels of the two runs' cell masks given to the same cell "
        "over voxels given to a cell by either.\n\n"
        "Plots: `penetration.png` (x: frame, y: the frame's deepest interpenetration in µm), "
        "`time.png` (x: frame, y: wall seconds per frame; frame 0's is the set-up: geometry, "
        "engine, the first outputs), blue fem, orange rigid; the axis ends carry their values. ";
  if (preview_frame >= 0) {
    md << "`preview_" << preview_frame << ".png`: the cell masks of frame " << preview_frame
       << " seen along z, fem left, rigid right.\n";
  } else {
    md << "No preview: the scene writes no masks (microscope.voxel_size).\n";
  }
  return md.str();
}

}  // namespace filosim::pipeline_internal

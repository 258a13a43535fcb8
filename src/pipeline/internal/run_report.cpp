#include "pipeline/internal/run_report.h"

#include <algorithm>

#include "common/version.h"
#include "io/sha256.h"
#include "pipeline/provenance.h"

namespace filosim::pipeline_internal {
namespace {

nlohmann::json effects(const Effects& e) {
  nlohmann::json collisions = nlohmann::json::array(), optics = nlohmann::json::array();
  const auto add = [](nlohmann::json& list, bool on, const char* name) {
    if (on) list.push_back(name);
  };
  add(collisions, e.collisions.body_body, "body-body");
  add(collisions, e.collisions.body_filopodium, "body-filopodium");
  add(collisions, e.collisions.filopodium_filopodium, "filopodium-filopodium");
  add(collisions, e.collisions.self, "self");
  add(collisions, e.collisions.obstacle, "obstacle");
  add(optics, e.optics.blur, "blur");
  add(optics, e.optics.illumination, "illumination");
  add(optics, e.optics.shot_noise, "shot-noise");
  add(optics, e.optics.dark_current, "dark-current");
  add(optics, e.optics.readout_noise, "readout-noise");
  add(optics, e.optics.background, "background");
  return {{"mechanics", e.mechanics},   {"filopodia", e.filopodia}, {"collisions", collisions},
          {"tip_forces", e.tip_forces}, {"texture", e.texture},     {"optics", optics}};
}

}  // namespace

nlohmann::json run_header(const RunContext& c, int threads) {
  nlohmann::json provenance_json = nlohmann::json::object();
  for (const auto& [k, v] : provenance()) provenance_json[k] = v;
  nlohmann::json scene = {{"path", c.scene.source_file}, {"name", c.scene.info.name}};
  if (!c.scene.source_file.empty()) scene["sha256"] = sha256_of_file(c.scene.source_file);
  return {{"version", std::string(version())},
          {"scene", scene},
          {"seed", c.scene.info.seed},
          {"threads", threads},
          {"engine", c.scene.solver.engine == Engine::rigid ? "rigid" : "fem"},
          {"provenance", provenance_json},
          {"effects", effects(c.scene.effects)}};
}

nlohmann::json mesh_report(const Geometry& g) {
  nlohmann::json cells = nlohmann::json::array(), filopodia = nlohmann::json::array();
  for (const CellGeometry& c : g.cells) {
    cells.push_back({{"cell", c.label},
                     {"tets", c.mesh.tet_count()},
                     {"nodes", c.mesh.node_count()},
                     {"surface_triangles", c.surface.triangles.cols()},
                     {"volume_um3", c.rest_volume_um3},
                     {"min_dihedral_deg", c.quality.min_dihedral_deg},
                     {"max_dihedral_deg", c.quality.max_dihedral_deg},
                     {"max_radius_edge_ratio", c.quality.max_radius_edge_ratio}});
  }
  for (const FilopodiumGeometry& f : g.filopodia) {
    filopodia.push_back({{"label", f.label}, {"cell", f.cell}, {"nodes", f.node_count()}});
  }
  return {{"cells", cells}, {"filopodia", filopodia}};
}

nlohmann::json stage_report(const StageClock& clock) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, s] : clock.stats()) {
    out[name] = {{"calls", s.calls}, {"seconds", s.seconds}};
  }
  return out;
}

nlohmann::json mechanics_report(const MechanicsTotals& t) {
  return {{"steps", t.steps},
          {"contacts_total", t.contact_rows_total},
          {"deferred_rows_total", t.deferred_rows_total},
          {"steps_resolved", t.steps_resolved},
          {"max_penetration_um", t.max_penetration_um},
          {"max_attachment_error_um", t.max_attachment_error_um},
          {"pgs_iterations_mean", t.pgs_iterations_mean()},
          {"pgs_iterations_max", t.pgs_iterations_max},
          {"steps_at_max_iterations", t.steps_at_max_iterations},
          {"fast_filopodium_steps", t.fast_filopodium_steps},
          {"infeasible_steps", t.infeasible_steps},
          {"epa_contacts", t.epa_contacts},
          {"body_cg_iterations_mean", t.body_cg_iterations_mean()},
          {"body_factorizations", t.body_factorizations}};
}

nlohmann::json relaxation_report(const Relaxation& r) {
  const auto of_class = [](const ClassRelaxation& c) {
    return nlohmann::json{{"components", c.components},
                          {"slowest_time_constant_s", c.slowest_time_constant_s},
                          {"smallest_damping_ratio", c.smallest_damping_ratio},
                          {"underdamped", c.underdamped},
                          {"overdamped", c.underdamped == 0}};
  };
  return {{"bodies", of_class(r.bodies)}, {"filopodia", of_class(r.filopodia)}};
}

void add_mode_report(nlohmann::json& entry, double floor_scale,
                     const std::optional<ModeDamping>& mode) {
  entry["mass_floor_scale"] = floor_scale;
  if (mode) {
    entry["slowest_mode"] = {{"time_constant_s", mode->time_constant_s()},
                             {"damping_ratio", mode->damping_ratio()}};
  }
}

nlohmann::json wall_seconds_report(const StageClock& clock, double total_s) {
  double phases[5] = {0, 0, 0, 0, 0};  // geometry, mechanics, texture, optics, output
  for (const auto& [name, s] : clock.stats()) {
    const int phase = name == "geometry"                       ? 0
                      : name.rfind("mechanics", 0) == 0        ? 1
                      : name == "texture" || name == "phantom" ? 2
                      : name.rfind("optics", 0) == 0           ? 3
                                                               : 4;
    // Finer splits ("optics.camera.integration") are already inside their parent stage.
    if (std::count(name.begin(), name.end(), '.') <= 1) phases[phase] += s.seconds;
  }
  return {{"total", total_s},     {"geometry", phases[0]}, {"mechanics", phases[1]},
          {"texture", phases[2]}, {"optics", phases[3]},   {"output", phases[4]}};
}

}  // namespace filosim::pipeline_internal

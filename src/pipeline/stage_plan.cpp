#include "pipeline/stage_plan.h"

#include <algorithm>

namespace filosim {

bool scene_has_filopodia(const Scene& scene) {
  if (!scene.effects.filopodia) return false;
  return std::any_of(scene.cells.begin(), scene.cells.end(), [](const CellSpec& c) {
    return c.filopodia.count > 0 || !c.explicit_filopodia.empty();
  });
}

bool scene_writes_masks(const Scene& scene) {
  return scene.output.labels && scene.microscope.has_voxel_size;
}

std::vector<std::string> plan_stages(const Scene& s) {
  std::vector<std::string> plan = {"geometry"};
  const Effects& e = s.effects;
  const OutputSpec& o = s.output;
  if (e.mechanics) {
    plan.push_back("mechanics.dynamics");
    if (e.collisions.any()) plan.push_back("mechanics.detection");
    // Rows exist when filopodia are attached to bodies or contacts can occur. The rigid engine
    // has no response stage of its own: Bullet's substeps (mechanics.dynamics) detect and
    // resolve contacts together, and mechanics.detection is its penetration measurement.
    const bool rows = e.collisions.any() || scene_has_filopodia(s);
    if (rows && s.solver.engine == Engine::fem) plan.push_back("mechanics.response");
  }
  // The texture is made only for an output that uses it.
  const bool fluorescence = e.texture && (o.images || o.phantom);
  if (fluorescence) {
    plan.push_back("texture");
    plan.push_back("phantom");
  }
  if (o.images) {
    if (e.optics.blur) plan.push_back("optics.blur");
    if (e.optics.illumination) plan.push_back("optics.illumination");
    plan.push_back("optics.camera");
    plan.push_back("output.images");
  }
  if (o.labels) plan.push_back("output.labels");
  if (o.meshes) plan.push_back("output.meshes");
  if (o.phantom) plan.push_back("output.phantom");
  if (o.contacts && e.mechanics && e.collisions.any()) plan.push_back("output.contacts");
  if (o.previews && (o.images || scene_writes_masks(s))) plan.push_back("output.previews");
  return plan;
}

bool plans(const std::vector<std::string>& plan, const std::string& name) {
  return std::find(plan.begin(), plan.end(), name) != plan.end();
}

}  // namespace filosim

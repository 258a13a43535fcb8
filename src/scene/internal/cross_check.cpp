// Checks between sections that can only run once the whole scene is read. (Checks that need
// one earlier section, like material references and trajectories, run in the section readers;
// the geometry adds overlaps, fits and meshes.)
#include "scene/internal/sections.h"

namespace filosim::scene_internal {

void cross_check(TableReader& root, Scene& scene, bool images_given) {
  Effects& e = scene.effects;
  TableReader effects = root.table("effects");
  bool any_tip_force = false;
  for (const CellSpec& c : scene.cells) {
    any_tip_force = any_tip_force || (c.filopodia.count > 0 && c.filopodia.tip_force.present);
    for (const auto& f : c.explicit_filopodia) any_tip_force = any_tip_force || f.tip_force.present;
  }
  if (!effects.has("tip_forces")) {
    e.tip_forces = any_tip_force && e.filopodia && e.mechanics;
  } else if (!e.tip_forces && any_tip_force) {
    effects.warning("tip_forces", "is false: the cells' tip_force settings are not used");
  }

  TableReader output = root.table("output");
  const MicroscopeSpec& m = scene.microscope;
  if (scene.output.images && !e.texture) {
    output.error("images", "microscope images need effects.texture (nothing would fluoresce)");
  }
  if (scene.output.phantom && !e.texture) {
    output.error("phantom", "the phantom needs effects.texture");
  }
  TableReader microscope = root.table("microscope");
  if ((scene.output.images || scene.output.phantom) && !m.has_voxel_size) {
    microscope.error("voxel_size", std::string("required key is missing: output.") +
                                       (scene.output.images ? "images" : "phantom") +
                                       " needs the microscope's voxel size");
  }
  if (e.optics.any() && !scene.output.images) {
    effects.warning("optics", "is set but output.images is off");
  }
  if (images_given && !scene.output.images && scene.output.previews && !m.has_voxel_size) {
    output.warning("previews", "there is nothing to preview without images or masks");
  }
  const bool obstacles = !scene.obstacles.empty() || scene.info.walls;
  if (obstacles && !e.collisions.obstacle && e.mechanics) {
    root.warning(scene.obstacles.empty() ? "scene" : "obstacle",
                 "obstacles or walls are defined but \"obstacle\" is not in effects.collisions");
  }
  if (e.collisions.obstacle && !obstacles) {
    effects.warning("collisions", "\"obstacle\" is listed but there are no obstacles or walls");
  }
}

}  // namespace filosim::scene_internal

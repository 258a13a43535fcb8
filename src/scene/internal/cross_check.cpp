// Checks between sections that can only run once the whole scene is read. (Checks that need
// one earlier section, like material references and trajectories, run in the section readers;
// the geometry adds overlaps, fits and meshes.)
#include "scene/internal/sections.h"

namespace filosim::scene_internal {
namespace {

const char* kAxis[] = {"x", "y", "z"};

// Frames that cannot show the cells: smaller than a cell, or voxels so coarse that a cell
// covers fewer than two of them across (a 1 × 1 × 1 frame is legal, and useless).
void check_frame_against_cells(TableReader& root, const Scene& scene) {
  const MicroscopeSpec& m = scene.microscope;
  if (!m.has_voxel_size || !(scene.output.images || scene.output.labels)) return;
  TableReader microscope = root.table("microscope");
  const char* key = microscope.has("size") ? "size" : "voxel_size";
  for (const CellSpec& c : scene.cells) {
    if (c.body.shape == BodyShape::mesh) continue;  // its size is known once it is read
    const double diameter = 2.0 * c.body.radii_um.minCoeff();
    for (int k = 0; k < 3; ++k) {
      const double extent = m.size[k] * m.voxel_size_um[k];
      const std::string cell = "cell " + std::to_string(c.label);
      if (extent < diameter) {
        microscope.warning(key, "the frame is " + format_rounded(extent, Dimension::length) +
                                    " along " + kAxis[k] + ", less than " + cell + " (at least " +
                                    format_rounded(diameter, Dimension::length) +
                                    " across): no frame shows the whole cell");
        return;
      }
      if (diameter < 2.0 * m.voxel_size_um[k]) {
        microscope.warning("voxel_size", cell + " is " +
                                             format_rounded(diameter, Dimension::length) +
                                             " across, less than two voxels along " + kAxis[k] +
                                             ": its mask and image cannot show its shape");
        return;
      }
    }
  }
}

}  // namespace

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
  if (scene.cells.empty()) {
    root.warning("cell", "the scene has no [[cell]]: the frames show no cells");
  }
  check_frame_against_cells(root, scene);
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

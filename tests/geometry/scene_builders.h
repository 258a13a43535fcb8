#pragma once
// Scenes built in code for the geometry tests (the TOML loader is tested elsewhere).
#include <string>

#include "scene/scene.h"

namespace filosim::test {

/// A cell with an ellipsoidal body (no roughness) and no filopodia.
inline CellSpec ellipsoid_cell(int label, const Vec3& center_um, const Vec3& radii_um,
                               double mesh_size_um) {
  CellSpec c;
  c.label = label;
  c.name = "cell-" + std::to_string(label);
  c.material = "body";
  c.body.shape = BodyShape::ellipsoid;
  c.body.center_um = center_um;
  c.body.radii_um = radii_um;
  c.body.mesh_size_um = mesh_size_um;
  c.filopodia.material = "filopodium";
  return c;
}

/// Generated filopodia as in the paper's scenes: length 1–2.5 µm, radius 0.15 µm, bend 0–40°.
inline FilopodiaSpec paper_filopodia(int count) {
  FilopodiaSpec f;
  f.count = count;
  f.material = "filopodium";
  f.length_um = {1.0, 2.5};
  f.radius_um = {0.15, 0.15};
  f.bend_rad = {0.0, 40.0 * 3.14159265358979323846 / 180.0};
  f.tip_force.present = true;
  f.tip_force.magnitude_pn = {100.0, 200.0};
  return f;
}

inline Scene scene_with(std::vector<CellSpec> cells, std::uint64_t seed = 1) {
  Scene s;
  s.info.name = "geometry test";
  s.info.seed = seed;
  s.info.frames = 1;
  s.cells = std::move(cells);
  return s;
}

}  // namespace filosim::test

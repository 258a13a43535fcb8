#pragma once
// The paper's cell-body material (Sect. 3): E = 10 kPa, ν = 0.45, Rayleigh mass and stiffness
// 0.1, density 1000 kg/m³, with h = 0.01 s and the default mass floor 0.01.
#include "scene/scene.h"

namespace filosim::test {

inline Material paper_body_material() {
  Material m;
  m.name = "paper body";
  m.young_pa = 1e4;
  m.poisson = 0.45;
  m.density_mg_per_um3 = 1e-9;
  m.rayleigh_mass_per_s = 0.1;
  m.rayleigh_stiffness_s = 0.1;
  return m;
}

inline constexpr double kPaperTimeStep = 0.01;   ///< [s]
inline constexpr double kPaperMassRatio = 0.01;  ///< solver.min_mass_ratio default

}  // namespace filosim::test

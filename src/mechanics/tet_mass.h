#pragma once
// Lumped nodal masses of a tet body and the numerical mass floor (docs/scene-format.md,
// solver.min_mass_ratio; docs/architecture.md, "Scale warning").
#include <vector>

#include "common/types.h"
#include "mechanics/tet_element.h"

namespace filosim {

/// m_i = ρ Σ V_e / 4 over the tetrahedra of node i [mg]; density [mg/µm³], > 0.
VecX tet_lumped_masses(const Mat4Xi& tets, const std::vector<TetRestData>& rest,
                       Eigen::Index node_count, double density_mg_per_um3);

/// Raises every mass to at least ratio · h² · k_i, k_i the largest diagonal entry of node i's
/// rest stiffness block [pN/µm], so that no mode is held by a mass 10⁹ times below its
/// stiffness term. ratio >= 0 (0: no floor), time_step_s > 0. Returns how many were raised.
int apply_mass_floor(VecX& masses, const VecX& stiffness_diagonal, double ratio,
                     double time_step_s);

}  // namespace filosim

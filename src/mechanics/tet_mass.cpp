#include "mechanics/tet_mass.h"

#include <cassert>

namespace filosim {

VecX tet_lumped_masses(const Mat4Xi& tets, const std::vector<TetRestData>& rest,
                       Eigen::Index node_count, double density_mg_per_um3) {
  VecX masses = VecX::Zero(node_count);
  for (Eigen::Index e = 0; e < tets.cols(); ++e) {
    const double quarter = 0.25 * density_mg_per_um3 * rest[static_cast<size_t>(e)].volume_um3;
    for (int a = 0; a < 4; ++a) masses[tets(a, e)] += quarter;
  }
  return masses;
}

int apply_mass_floor(VecX& masses, const VecX& stiffness_diagonal, double ratio,
                     double time_step_s) {
  assert(masses.size() == stiffness_diagonal.size());
  int raised = 0;
  const double factor = ratio * time_step_s * time_step_s;
  for (Eigen::Index i = 0; i < masses.size(); ++i) {
    const double floor = factor * stiffness_diagonal[i];
    if (masses[i] < floor) {
      masses[i] = floor;
      ++raised;
    }
  }
  return raised;
}

}  // namespace filosim

#include "mechanics/mode_damping.h"

#include <cassert>
#include <cmath>
#include <limits>

namespace filosim {

double ModeDamping::damping_ratio() const {
  assert(stiffness > 0 && mass >= 0);
  if (mass == 0) return std::numeric_limits<double>::infinity();
  return damping / (2 * std::sqrt(stiffness * mass));
}

double ModeDamping::time_constant_s() const {
  assert(stiffness > 0);
  if (damping <= 0) return std::numeric_limits<double>::infinity();
  const double discriminant = damping * damping - 4 * mass * stiffness;
  if (discriminant >= 0) return (damping + std::sqrt(discriminant)) / (2 * stiffness);
  return 2 * mass / damping;
}

ModeDamping rayleigh_mode(double eigenvalue, double rayleigh_mass_per_s,
                          double rayleigh_stiffness_s, double other_damping) {
  return {1.0, rayleigh_mass_per_s + rayleigh_stiffness_s * eigenvalue + other_damping, eigenvalue};
}

}  // namespace filosim

#include "mechanics/material.h"

#include <sstream>

#include "common/error.h"

namespace filosim {

LameParameters lame_parameters(double young_pa, double poisson) {
  if (!(young_pa > 0.0) || !(poisson > -1.0) || !(poisson < 0.5)) {
    std::ostringstream msg;
    msg << "elastic material needs E > 0 and -1 < nu < 0.5, got E = " << young_pa
        << " Pa, nu = " << poisson;
    throw NumericalError(msg.str());
  }
  LameParameters p;
  p.mu_pa = young_pa / (2.0 * (1.0 + poisson));
  p.lambda_pa = young_pa * poisson / ((1.0 + poisson) * (1.0 - 2.0 * poisson));
  return p;
}

}  // namespace filosim

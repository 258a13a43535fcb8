#include "mechanics/preconditioned_cg.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace filosim {

PcgResult solve_pcg(const std::function<void(const VecX&, VecX&)>& multiply,
                    const std::function<void(const VecX&, VecX&)>& precondition, const VecX& b,
                    VecX& x, double tolerance, int max_iterations) {
  PcgResult result;
  if (!(b.cwiseAbs().maxCoeff() > 0.0)) {  // b = 0: x = 0 (or b is not finite)
    result.converged = b.allFinite();
    x = VecX::Zero(b.size());
    return result;
  }
  VecX r = b, z(b.size()), q(b.size());
  if (x.size() == b.size()) {  // a starting guess
    multiply(x, q);
    r = b - q;
  } else {
    x = VecX::Zero(b.size());
  }
  precondition(r, z);
  double rz = r.dot(z);
  const auto relative = [&](double rz_now) {
    const double scale = b.dot(x);
    return scale > 0.0 ? std::sqrt(std::max(rz_now, 0.0) / scale)
                       : std::numeric_limits<double>::infinity();
  };
  result.relative_residual = relative(rz);
  if (result.relative_residual <= tolerance) {
    result.converged = true;
    return result;
  }
  VecX p = z;
  while (result.iterations < max_iterations) {
    multiply(p, q);
    const double pq = p.dot(q);
    if (!(pq > 0.0) || !std::isfinite(pq)) break;
    const double alpha = rz / pq;
    x += alpha * p;
    r -= alpha * q;
    ++result.iterations;
    precondition(r, z);
    const double rz_next = r.dot(z);
    if (!std::isfinite(rz_next)) break;
    result.relative_residual = relative(rz_next);
    if (result.relative_residual <= tolerance) {
      result.converged = true;
      break;
    }
    p = z + (rz_next / rz) * p;
    rz = rz_next;
  }
  return result;
}

}  // namespace filosim

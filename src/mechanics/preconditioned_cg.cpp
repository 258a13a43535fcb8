#include "mechanics/preconditioned_cg.h"

#include <algorithm>
#include <cmath>

namespace filosim {

PcgResult solve_pcg(const std::function<void(const VecX&, VecX&)>& multiply,
                    const std::function<void(const VecX&, VecX&)>& precondition, const VecX& b,
                    VecX& x, double tolerance, int max_iterations) {
  PcgResult result;
  VecX r = b, z(b.size()), q(b.size());
  precondition(r, z);
  const double reference = std::sqrt(r.dot(z));
  if (!(reference > 0.0)) {  // b = 0 (or P⁻¹ not positive on it): x = 0
    result.converged = reference == 0.0;
    x = VecX::Zero(b.size());
    return result;
  }
  if (x.size() == b.size()) {  // a starting guess
    multiply(x, q);
    r = b - q;
    precondition(r, z);
  } else {
    x = VecX::Zero(b.size());
  }
  double rz = r.dot(z);
  result.relative_residual = std::sqrt(std::max(rz, 0.0)) / reference;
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
    result.relative_residual = std::sqrt(std::max(rz_next, 0.0)) / reference;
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

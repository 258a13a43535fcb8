#pragma once
// Preconditioned conjugate gradients for A x = b with A symmetric positive definite and an SPD
// preconditioner P ≈ A applied as z = P⁻¹ r. The warped mode of a tet body (tet_body.h) solves
// its free motion with it, P being the rest system matrix rotated node by node: P⁻¹A is close
// to the identity while element rotations stay close to the nodes', so a few iterations reach
// rounding-level accuracy.
#include <functional>

#include "common/types.h"

namespace filosim {

struct PcgResult {
  bool converged = false;
  int iterations = 0;
  /// sqrt(rᵀ P⁻¹ r) / sqrt(bᵀ P⁻¹ b) at exit (0 for b = 0).
  double relative_residual = 0.0;
};

/// Solves A x = b, starting from x if it has b's size and from 0 otherwise. `multiply(v, out)`: out
/// = A v; `precondition(r, out)`: out = P⁻¹ r. Stops when the residual's P⁻¹-norm is at most
/// `tolerance` times b's, after `max_iterations`, or when a number is not finite (then converged =
/// false).
PcgResult solve_pcg(const std::function<void(const VecX&, VecX&)>& multiply,
                    const std::function<void(const VecX&, VecX&)>& precondition, const VecX& b,
                    VecX& x, double tolerance, int max_iterations);

}  // namespace filosim

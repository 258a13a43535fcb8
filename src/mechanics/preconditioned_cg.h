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
  /// sqrt(rᵀ P⁻¹ r) / sqrt(bᵀ x) at exit (0 for b = 0; infinite while bᵀ x <= 0).
  double relative_residual = 0.0;
};

/// Solves A x = b, starting from x if it has b's size and from 0 otherwise. `multiply(v, out)`: out
/// = A v; `precondition(r, out)`: out = P⁻¹ r. Stops when sqrt(rᵀ P⁻¹ r) is at most `tolerance`
/// times sqrt(bᵀ x), after `max_iterations`, or when a number is not finite (then converged =
/// false).
///
/// The rule is a relative error in the energy norm: with P ≈ A, rᵀ P⁻¹ r ≈ ‖x* − x‖²_A, and
/// bᵀ x → x*ᵀ A x* = ‖x*‖²_A. Its scale costs one dot product per iteration, where bᵀ P⁻¹ b
/// would cost one more application of P⁻¹ per solve (a sparse substitution through a body's
/// factor: an eighth of a body's free motion at 5 iterations).
PcgResult solve_pcg(const std::function<void(const VecX&, VecX&)>& multiply,
                    const std::function<void(const VecX&, VecX&)>& precondition, const VecX& b,
                    VecX& x, double tolerance, int max_iterations);

}  // namespace filosim

#pragma once
// The exact reference solver of a small mixed LCP (mechanics/lcp_problem.h), for tests: enumeration
// of the active sets of the contact rows. For an active set A (all equality rows and some contacts)
// the rows of A are solved as equations, W_AA λ_A = −q_A (rank-revealing, in the scaled space where
// W̃ has unit diagonal, so redundant rows are fine), the others get λ = 0; the set is a solution
// when the equations are consistent, λ ≥ 0 on its contacts and δ ≥ 0 on the contacts left out. Sets
// are tried by increasing size, so the solution found first is a basic one. δ is the same for every
// solution (the problem is a convex QP); λ need not be. Cost: 2^contacts small dense solves: meant
// for ≲ 12 contacts.
#include <vector>

#include "common/types.h"
#include "mechanics/lcp_problem.h"

namespace filosim {

struct ExactLcpSolution {
  bool solvable = false;  ///< false: no active set works, the problem is infeasible
  VecX impulse;           ///< λ of the solution found
  VecX violation;         ///< δ = q + W λ
  std::vector<Eigen::Index> active_contacts;  ///< the contacts solved as equations
};

/// `tolerance` is relative: an equation or sign holds when it does to tolerance × the
/// magnitude of the terms it sums (|q_i| + Σ_j |W_ij λ_j|), λ ≥ −tolerance × max |λ|.
/// Throws std::invalid_argument above 20 contact rows.
ExactLcpSolution solve_lcp_by_enumeration(const LcpProblem& problem, double tolerance = 1e-10);

}  // namespace filosim

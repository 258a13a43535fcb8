#pragma once
// Random mixed LCPs with a planted solution, for the solver tests. W = B Bᵀ with B: m × k
// (k < m gives redundant rows, W singular), entries N(0, 1/k) × compliance; the planted λ* and
// δ* are complementary (each contact either pressed, λ* > 0 = δ*, or open, λ* = 0 < δ*;
// equality rows δ* = 0) and q = δ* − Wλ*. So the problem is solvable by construction and δ*
// is its unique violation vector, whatever the rank of W.
#include <vector>

#include "common/random.h"
#include "mechanics/lcp_problem.h"

namespace filosim::test {

struct LcpShape {
  int contacts = 4;
  std::vector<int> equality_blocks;  ///< sizes of equality blocks; 1 = a lone row (block -1)
  int rank = -1;                     ///< k, the rank of W; -1: m + 4 (full rank)
  double pressed_fraction = 0.5;     ///< probability that a contact is pressed
  double compliance = 1e-3;          ///< scale of W [µm per pN·s]
  double impulse = 10;               ///< scale of λ* [pN·s]
  double gap = 0.05;                 ///< scale of δ* of open contacts [µm]
};

struct PlantedLcp {
  LcpProblem problem;
  VecX impulse;    ///< λ*
  VecX violation;  ///< δ*
};

/// Rows in a random order (blocks not contiguous), residual scales 1.
PlantedLcp planted_lcp(RandomStream& random, const LcpShape& shape);

/// A problem with W given densely (stored sparse, zeros dropped), residual scales 1.
LcpProblem dense_lcp(const MatX& w, const VecX& q, std::vector<ConstraintKind> kinds,
                     std::vector<int> blocks = {});

}  // namespace filosim::test

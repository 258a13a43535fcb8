#include "random_lcp.h"

#include <algorithm>
#include <cmath>

namespace filosim::test {

LcpProblem dense_lcp(const MatX& w, const VecX& q, std::vector<ConstraintKind> kinds,
                     std::vector<int> blocks) {
  LcpProblem p;
  p.compliance = w.sparseView(1.0, 0.0);
  p.free_violation = q;
  p.kinds = std::move(kinds);
  p.blocks = blocks.empty() ? std::vector<int>(p.kinds.size(), -1) : std::move(blocks);
  p.residual_scale = VecX::Ones(q.size());
  return p;
}

PlantedLcp planted_lcp(RandomStream& random, const LcpShape& shape) {
  std::vector<ConstraintKind> kinds;
  std::vector<int> blocks;
  int next_block = 0;
  for (int size : shape.equality_blocks) {
    const int id = size > 1 ? next_block++ : -1;
    for (int r = 0; r < size; ++r) {
      kinds.push_back(ConstraintKind::equality);
      blocks.push_back(id);
    }
  }
  for (int c = 0; c < shape.contacts; ++c) {
    kinds.push_back(ConstraintKind::contact);
    blocks.push_back(-1);
  }
  const auto m = static_cast<Eigen::Index>(kinds.size());
  // Fisher–Yates on the row order, so blocks and kinds interleave.
  std::vector<Eigen::Index> order(static_cast<std::size_t>(m));
  for (Eigen::Index i = 0; i < m; ++i) order[i] = i;
  for (Eigen::Index i = m - 1; i > 0; --i) std::swap(order[i], order[random.uniform_int(0, i)]);

  PlantedLcp out;
  out.problem.kinds.resize(kinds.size());
  out.problem.blocks.resize(blocks.size());
  for (Eigen::Index i = 0; i < m; ++i) {
    out.problem.kinds[i] = kinds[order[i]];
    out.problem.blocks[i] = blocks[order[i]];
  }
  const Eigen::Index k = shape.rank < 0 ? m + 4 : shape.rank;
  MatX b(m, k);
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = 0; j < k; ++j) b(i, j) = random.normal() / std::sqrt(double(k));
  }
  const MatX w = shape.compliance * b * b.transpose();
  out.impulse = VecX::Zero(m);
  out.violation = VecX::Zero(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    if (out.problem.kinds[i] == ConstraintKind::equality) {
      out.impulse[i] = shape.impulse * random.normal();
    } else if (random.uniform() < shape.pressed_fraction) {
      out.impulse[i] = shape.impulse * random.uniform(0.1, 1.0);
    } else {
      out.violation[i] = shape.gap * random.uniform(0.1, 1.0);
    }
  }
  out.problem.compliance = w.sparseView(1.0, 0.0);
  out.problem.free_violation = out.violation - w * out.impulse;
  out.problem.residual_scale = VecX::Ones(m);
  return out;
}

}  // namespace filosim::test

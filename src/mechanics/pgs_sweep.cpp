#include "mechanics/pgs_sweep.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace filosim {

using Sparse = Eigen::SparseMatrix<double>;

namespace {

std::vector<GaussSeidelUnit> group_units(const LcpProblem& p) {
  std::vector<GaussSeidelUnit> units;
  std::unordered_map<int, std::size_t> unit_of_block;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    const bool contact = p.kinds[i] == ConstraintKind::contact;
    if (!contact && p.blocks[i] >= 0) {
      auto [it, inserted] = unit_of_block.try_emplace(p.blocks[i], units.size());
      if (inserted) units.emplace_back();
      units[it->second].rows.push_back(i);
    } else {
      units.emplace_back();
      units.back().rows.push_back(i);
      units.back().contact = contact;
    }
  }
  return units;
}

MatX diagonal_block(const Sparse& w, const std::vector<Eigen::Index>& rows) {
  const auto b = static_cast<Eigen::Index>(rows.size());
  MatX block = MatX::Zero(b, b);
  for (Eigen::Index l = 0; l < b; ++l) {
    // Only the part of the column between the block's first and last row (its rows are
    // sorted): a root's six adjacent rows, where the whole column spans every row of its body.
    const Eigen::Index j = rows[l];
    const int* const begin = w.innerIndexPtr() + w.outerIndexPtr()[j];
    const int* const end = w.isCompressed() ? w.innerIndexPtr() + w.outerIndexPtr()[j + 1]
                                            : begin + w.innerNonZeroPtr()[j];
    const int* p = std::lower_bound(begin, end, rows.front());
    for (; p != end && *p <= rows.back(); ++p) {
      const auto pos = std::lower_bound(rows.begin(), rows.end(), *p);
      if (pos != rows.end() && *pos == *p)
        block(pos - rows.begin(), l) = w.valuePtr()[p - w.innerIndexPtr()];
    }
  }
  return block;
}

// factor_unit() for a unit of one row, by the same operations the general case does on a 1 × 1
// block (whose eigenvalue is its entry and eigenvector 1), without the eigensolver and the
// dense block: most units are single contact rows, and building them was most of a solve's
// set-up (0.77 of 2.9 s of projected Gauss-Seidel in the compressed two-cell paper scene).
void factor_row(GaussSeidelUnit& u, const Sparse& w, double rank_tolerance) {
  const Eigen::Index i = u.rows[0];
  const double entry = w.coeff(i, i);  // a binary search in column i; 0 if not stored
  const double scale = entry > 0 ? 1 / std::sqrt(entry) : 0;
  const double scaled = (scale * entry) * scale;
  u.inverse.resize(1, 1);
  if (scaled > rank_tolerance) {
    u.inverse(0, 0) = (scale * (1 / scaled)) * scale;
  } else {
    u.inverse(0, 0) = 0;
    u.null_directions.push_back(VecX::Constant(1, scale > 0 ? scale : 1.0));
  }
}

// The pseudo-inverse and null space of W_BB in the scaled space (unit diagonal), mapped back:
// W_BB⁺ = D (D W_BB D)⁺ D. A row without compliance (W_ii ≤ 0) is a null direction by itself.
void factor_unit(GaussSeidelUnit& u, const Sparse& w, double rank_tolerance) {
  if (u.rows.size() == 1) {
    factor_row(u, w, rank_tolerance);
    return;
  }
  const MatX block = diagonal_block(w, u.rows);
  const Eigen::Index b = block.rows();
  VecX scale(b);
  for (Eigen::Index k = 0; k < b; ++k) {
    scale[k] = block(k, k) > 0 ? 1 / std::sqrt(block(k, k)) : 0;
  }
  const MatX scaled = scale.asDiagonal() * block * scale.asDiagonal();
  Eigen::SelfAdjointEigenSolver<MatX> eig(scaled);
  MatX pinv = MatX::Zero(b, b);
  for (Eigen::Index k = 0; k < b; ++k) {
    const double ev = eig.eigenvalues()[k];
    const VecX v = eig.eigenvectors().col(k);
    if (ev > rank_tolerance) {
      pinv += v * v.transpose() / ev;
    } else {
      VecX d(b);
      for (Eigen::Index j = 0; j < b; ++j) d[j] = scale[j] > 0 ? scale[j] * v[j] : v[j];
      u.null_directions.push_back(d);
    }
  }
  u.inverse = scale.asDiagonal() * pinv * scale.asDiagonal();
}

}  // namespace

std::vector<GaussSeidelUnit> make_gauss_seidel_units(const LcpProblem& problem,
                                                     double rank_tolerance) {
  std::vector<GaussSeidelUnit> units = group_units(problem);
  for (GaussSeidelUnit& u : units) factor_unit(u, problem.compliance, rank_tolerance);
  return units;
}

namespace {

// δ += W[:, i] Δ.
void add_column(const Sparse& w, Eigen::Index i, double delta, VecX& violation) {
  for (Sparse::InnerIterator it(w, i); it; ++it) violation[it.row()] += it.value() * delta;
}

}  // namespace

void gauss_seidel_sweep(const std::vector<GaussSeidelUnit>& units, const Sparse& w, double omega,
                        VecX& impulse, VecX& violation) {
  for (const GaussSeidelUnit& u : units) {
    if (u.rows.size() == 1) {
      const Eigen::Index i = u.rows[0];
      const double g = u.inverse(0, 0);
      if (g == 0) continue;
      double updated = impulse[i] - omega * g * violation[i];
      if (u.contact) updated = std::max(updated, 0.0);
      const double delta = updated - impulse[i];
      if (delta == 0) continue;
      impulse[i] = updated;
      add_column(w, i, delta, violation);
      continue;
    }
    const auto b = static_cast<Eigen::Index>(u.rows.size());
    VecX local(b);
    for (Eigen::Index k = 0; k < b; ++k) local[k] = violation[u.rows[k]];
    const VecX delta = -omega * (u.inverse * local);
    for (Eigen::Index k = 0; k < b; ++k) {
      impulse[u.rows[k]] += delta[k];
      add_column(w, u.rows[k], delta[k], violation);
    }
  }
}

}  // namespace filosim

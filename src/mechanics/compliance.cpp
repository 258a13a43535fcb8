#include "mechanics/compliance.h"

#include <algorithm>

#include "common/error.h"

#include <stdexcept>
#include <string>

namespace filosim {
namespace {

std::vector<Eigen::Index> dof_counts_of(std::span<Component* const> components) {
  std::vector<Eigen::Index> n(components.size(), 0);
  for (std::size_t c = 0; c < components.size(); ++c) {
    if (components[c] != nullptr) n[c] = components[c]->dof_count();
  }
  return n;
}

void throw_if_malformed(std::span<const ConstraintRow> rows, std::span<Component* const> components,
                        double h) {
  std::vector<std::string> problems = structural_problems(rows, dof_counts_of(components));
  if (!(h > 0)) problems.push_back("time step h is not > 0");
  for (const ConstraintRow& row : rows) {
    for (const ConstraintEntry& e : row.entries) {
      if (e.component >= 0 && static_cast<std::size_t>(e.component) < components.size() &&
          components[e.component] == nullptr) {
        problems.push_back("a row touches component " + std::to_string(e.component) +
                           ", which is null");
      }
    }
  }
  if (problems.empty()) return;
  std::string message = "Compliance: malformed constraint rows:";
  for (const std::string& p : problems) message += "\n  " + p;
  throw std::invalid_argument(message);
}

// One component's rows in a column of W being merged (Compliance::scatter_blocks).
struct Cursor {
  const std::vector<Eigen::Index>* local;  // the component's rows, ascending
  const MatX* block;
  Eigen::Index column;  // the column's position among the component's rows
  std::size_t next;     // the next of its rows to merge
};

// Each entry of a column is 0.0 plus the blocks' entries of its row in component order, as
// merge_any forms it (the same bits): a column of one component (a row on it alone) is a copy,
// one of two (a root row, a contact between two components) a two-way merge.
template <class Append>
void copy_column(const Cursor& c, Append&& append) {
  for (std::size_t l = 0; l < c.local->size(); ++l) {
    append(0.0 + (*c.block)(static_cast<Eigen::Index>(l), c.column), (*c.local)[l]);
  }
}

template <class Append>
void merge_columns(const Cursor& a, const Cursor& b, Append&& append) {
  const std::vector<Eigen::Index>& la = *a.local;
  const std::vector<Eigen::Index>& lb = *b.local;
  std::size_t i = 0, k = 0;
  while (i < la.size() || k < lb.size()) {
    if (k == lb.size() || (i < la.size() && la[i] < lb[k])) {
      append(0.0 + (*a.block)(static_cast<Eigen::Index>(i), a.column), la[i]);
      ++i;
    } else if (i == la.size() || lb[k] < la[i]) {
      append(0.0 + (*b.block)(static_cast<Eigen::Index>(k), b.column), lb[k]);
      ++k;
    } else {
      append((0.0 + (*a.block)(static_cast<Eigen::Index>(i), a.column)) +
                 (*b.block)(static_cast<Eigen::Index>(k), b.column),
             la[i]);
      ++i;
      ++k;
    }
  }
}

template <class Append>
void merge_any(std::vector<Cursor>& cursors, Eigen::Index end, Append&& append) {
  for (;;) {
    Eigen::Index row = end;
    for (const Cursor& c : cursors) {
      if (c.next < c.local->size()) row = std::min(row, (*c.local)[c.next]);
    }
    if (row == end) return;
    double sum = 0.0;
    for (Cursor& c : cursors) {  // in component order
      if (c.next < c.local->size() && (*c.local)[c.next] == row) {
        sum += (*c.block)(static_cast<Eigen::Index>(c.next), c.column);
        ++c.next;
      }
    }
    append(sum, row);
  }
}

}  // namespace

Compliance::Compliance(std::span<const ConstraintRow> rows, std::span<Component* const> components,
                       double h)
    : row_count_(static_cast<Eigen::Index>(rows.size())), per_component_(components.size()) {
  throw_if_malformed(rows, components, h);

  // Which rows touch which component, and where each row sits in that component's H_c.
  std::vector<std::vector<Eigen::Triplet<double>>> entries(components.size());
  for (Eigen::Index i = 0; i < row_count_; ++i) {
    for (const ConstraintEntry& e : rows[i].entries) {
      std::vector<Eigen::Index>& local = per_component_[e.component].rows;
      if (local.empty() || local.back() != i) local.push_back(i);
      entries[e.component].emplace_back(static_cast<int>(local.size() - 1), static_cast<int>(e.dof),
                                        e.coefficient);
    }
  }
  for (std::size_t c = 0; c < components.size(); ++c) {
    if (!per_component_[c].rows.empty()) touched_.push_back(static_cast<int>(c));
  }

  // Each component alone: H_c and W_c = h H_c A_c⁻¹ H_cᵀ from its own factorisation.
  std::vector<MatX> blocks(touched_.size());
  for_each_component(touched_.size(), [&](std::size_t t) {
    const int c = touched_[t];
    PerComponent& pc = per_component_[c];
    pc.jacobian.resize(static_cast<Eigen::Index>(pc.rows.size()), components[c]->dof_count());
    pc.jacobian.setFromTriplets(entries[c].begin(), entries[c].end());
    MatX& block = blocks[t];
    block = components[c]->compliance(pc.jacobian);
    // h times the mean of the block and its transpose, in place: the same bits as
    // 0.5 (h B + (h B)ᵀ), as the sum of a pair does not depend on its order.
    for (Eigen::Index j = 0; j < block.cols(); ++j) {
      for (Eigen::Index i = 0; i <= j; ++i) {
        const double mean = 0.5 * (h * block(i, j) + h * block(j, i));
        block(i, j) = mean;
        block(j, i) = mean;
      }
    }
  });

  // Swapped in: Eigen 3.4's SparseMatrix has no move assignment, so `w_ = scatter_blocks(…)`
  // copied W.
  SparseMatrix w = scatter_blocks(blocks);
  w_.swap(w);
}

SparseMatrix Compliance::scatter_blocks(const std::vector<MatX>& blocks) const {
  // Per global row: the components it touches (as indices into touched_, ascending) and its
  // position among each one's rows, in CSR form (a vector per row was an allocation per row).
  struct Membership {
    int touched;
    Eigen::Index local;
  };
  const auto rows = static_cast<std::size_t>(row_count_);
  std::vector<int> member_begin(rows + 1, 0);
  std::size_t bound = 0;  // Σ m_c², at least W's nonzeros (each column a union of row lists)
  for (const int c : touched_) {
    const std::vector<Eigen::Index>& local = per_component_[c].rows;
    for (const Eigen::Index i : local) ++member_begin[static_cast<std::size_t>(i) + 1];
    bound += local.size() * local.size();
  }
  for (std::size_t i = 0; i < rows; ++i) member_begin[i + 1] += member_begin[i];
  std::vector<Membership> member(static_cast<std::size_t>(member_begin[rows]));
  std::vector<int> member_next(member_begin.begin(), member_begin.end() - 1);
  for (std::size_t t = 0; t < touched_.size(); ++t) {
    const std::vector<Eigen::Index>& local = per_component_[touched_[t]].rows;
    for (std::size_t l = 0; l < local.size(); ++l) {
      member[static_cast<std::size_t>(member_next[static_cast<std::size_t>(local[l])]++)] = {
          static_cast<int>(t), static_cast<Eigen::Index>(l)};
    }
  }
  // Column j of W is the union of the row lists of j's components (each ascending), entries of
  // one row summed in component order: the same bits for any thread count. Built straight into
  // W's compressed columns, sized once to that bound, by merging those lists (a triplet list of
  // every block entry, sorted and transposed, was a tenth of a crowded run; sorting each column,
  // a twelfth of the response; growing separate arrays and copying them into W, 4 % of the
  // compressed two-cell scene). The columns of one or two components, nearly all of them, are
  // copied or merged directly (a search of the cursors for every entry took 2.5 times as long).
  SparseMatrix w(row_count_, row_count_);
  w.data().resize(static_cast<Eigen::Index>(bound));
  double* values = w.valuePtr();
  int* inner = w.innerIndexPtr();
  int* outer = w.outerIndexPtr();
  outer[0] = 0;
  int size = 0;
  std::vector<Cursor> cursors;
  const auto append = [&](double sum, Eigen::Index row) {
    values[size] = sum;
    inner[size] = static_cast<int>(row);
    ++size;
  };
  for (Eigen::Index j = 0; j < row_count_; ++j) {
    cursors.clear();
    for (int k = member_begin[static_cast<std::size_t>(j)];
         k < member_begin[static_cast<std::size_t>(j) + 1]; ++k) {
      const Membership& m = member[static_cast<std::size_t>(k)];
      cursors.push_back({&per_component_[touched_[m.touched]].rows,
                         &blocks[static_cast<std::size_t>(m.touched)], m.local, 0});
    }
    if (cursors.size() == 1) {
      copy_column(cursors[0], append);
    } else if (cursors.size() == 2) {
      merge_columns(cursors[0], cursors[1], append);
    } else {
      merge_any(cursors, row_count_, append);
    }
    outer[j + 1] = size;
  }
  w.data().resize(size);
  return w;
}

const Compliance::PerComponent& Compliance::of(int component) const {
  return per_component_.at(static_cast<std::size_t>(component));
}

std::span<const Eigen::Index> Compliance::rows_of(int component) const {
  return of(component).rows;
}

const SparseRowMatrix& Compliance::jacobian(int component) const { return of(component).jacobian; }

VecX Compliance::local_impulse(const PerComponent& pc,
                               const Eigen::Ref<const VecX>& impulse) const {
  if (impulse.size() != row_count_) {
    throw std::invalid_argument("Compliance: impulse has " + std::to_string(impulse.size()) +
                                " entries for " + std::to_string(row_count_) + " rows");
  }
  VecX local(static_cast<Eigen::Index>(pc.rows.size()));
  for (std::size_t k = 0; k < pc.rows.size(); ++k) local[k] = impulse[pc.rows[k]];
  return local;
}

VecX Compliance::generalized_impulse(int component, const Eigen::Ref<const VecX>& impulse) const {
  const PerComponent& pc = of(component);
  if (pc.rows.empty()) return VecX();
  return pc.jacobian.transpose() * local_impulse(pc, impulse);
}

std::vector<VecX> Compliance::velocity_changes(const Eigen::Ref<const VecX>& impulse,
                                               std::span<Component* const> components) const {
  if (components.size() != per_component_.size()) {
    throw std::invalid_argument("Compliance: not the constructor's components");
  }
  if (!impulse.allFinite()) {
    throw NumericalError("Compliance::velocity_changes: the impulse is not finite");
  }
  const VecX lambda = impulse;  // one copy shared read-only by the parallel tasks
  std::vector<VecX> dv(components.size());
  for_each_component(touched_.size(), [&](std::size_t t) {
    const int c = touched_[t];
    dv[static_cast<std::size_t>(c)] =
        components[c]->velocity_change(generalized_impulse(c, lambda));
  });
  return dv;
}

void Compliance::apply_velocity_changes(const std::vector<VecX>& velocity_changes,
                                        std::span<Component* const> components) const {
  if (components.size() != per_component_.size() ||
      velocity_changes.size() != per_component_.size()) {
    throw std::invalid_argument("Compliance: not the constructor's components");
  }
  for_each_component(touched_.size(), [&](std::size_t t) {
    const int c = touched_[t];
    components[c]->apply_velocity_change(velocity_changes[static_cast<std::size_t>(c)]);
  });
}

void Compliance::apply_correction(const Eigen::Ref<const VecX>& impulse,
                                  std::span<Component* const> components) const {
  apply_velocity_changes(velocity_changes(impulse, components), components);
}

}  // namespace filosim

#pragma once
// One constraint row of the step's LCP (docs/architecture.md, "Roots", "Contacts", "Response";
// paper Sect. 2.3, eq. 4).
//
// A row is a scalar function of the components' velocities. Written in the generalised
// velocity spaces of the components it touches (component.h), its entries are one row of H:
//
//     δ = δ_free + h Σ_c H_c Δv_c,
//
// where δ_free is the row's value at the free state and Δv_c the correction of component c.
// Kinds: an equality row wants δ = 0 (a root); a frictionless contact row obeys Signorini,
// δ ≥ 0 ⊥ λ ≥ 0, with λ the row's impulse [pN·s per unit of H] acting as Hᵀλ on the components.
// δ is in the row's own unit: µm for positions and gaps, rad for orientations; residual_scale
// converts it to a length so every row is judged by the same stopping rule.
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "common/types.h"

namespace filosim {

enum class ConstraintKind {
  equality,  ///< δ = 0, λ free
  contact,   ///< frictionless Signorini contact: δ ≥ 0, λ ≥ 0, δ λ = 0
};

const char* to_string(ConstraintKind k);

/// One nonzero of H: coefficient × (velocity DoF `dof` of component `component`).
struct ConstraintEntry {
  int component = 0;       ///< index into the step's list of components, >= 0
  Eigen::Index dof = 0;    ///< generalised velocity DoF of that component, in [0, dof_count)
  double coefficient = 0;  ///< ∂δ/∂x_dof [row unit per µm, or per rad for rotational DoFs]
};

/// Who a row belongs to, supplied by the caller so that a row that persists from one step to
/// the next (same primitive pair, same root) is recognised and warm-started. For a contact:
/// the two components and their primitives; for a root: body, tetrahedron, filopodium, 0 and the
/// row number 0–5. Only equality of keys matters.
struct ConstraintKey {
  std::uint64_t component_a = 0;
  std::uint64_t primitive_a = 0;
  std::uint64_t component_b = 0;
  std::uint64_t primitive_b = 0;
  std::uint32_t row = 0;

  friend bool operator==(const ConstraintKey&, const ConstraintKey&) = default;
};

struct ConstraintKeyHash {
  std::size_t operator()(const ConstraintKey& k) const;
};

struct ConstraintRow {
  ConstraintKind kind = ConstraintKind::contact;
  /// The row of H over one or more components; repeated (component, dof) pairs add up.
  std::vector<ConstraintEntry> entries;
  /// δ_free: the row's value at the free state [row unit]. Contact: gap − contact_distance;
  /// equality: the violation.
  double free_violation = 0;
  /// Length per unit of δ [µm per row unit], > 0: 1 for positions and gaps (µm), the
  /// filopodium radius for orientation rows (rad).
  double residual_scale = 1;
  /// Equality rows with the same block id >= 0 are solved together as one block (the 3 or 6
  /// rows of a root); -1: a row of its own. Contacts have -1.
  int block = -1;
  ConstraintKey key;
  /// The index of the record the row was made from in its maker's list (a contact row: its
  /// contact); -1 for rows that have none (roots).
  int source = -1;
};

/// Structural problems of a row list (component or DoF out of range, block id on a contact,
/// residual_scale not > 0), one message per problem; empty when the rows are well formed.
/// Numbers that are not finite are the solver's to report, not this check's.
std::vector<std::string> structural_problems(std::span<const ConstraintRow> rows,
                                             std::span<const Eigen::Index> dof_counts);

/// The components that the given rows touch, ascending and unique (e.g. to name the cells of
/// an infeasible step).
std::vector<int> components_of(std::span<const ConstraintRow> rows,
                               std::span<const Eigen::Index> row_indices);

/// The stopping measure of one row [µm] (docs/architecture.md, "Response"): for a contact
/// max(−δ, 0) and, where λ > 0, |δ|; for an equality |δ|; times the residual scale. NaN when
/// δ or λ is not finite, so that no comparison can pass it.
inline double row_residual(ConstraintKind kind, double violation, double impulse,
                           double residual_scale) {
  if (!std::isfinite(violation) || !std::isfinite(impulse)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  double r = 0;
  if (kind == ConstraintKind::equality || impulse > 0) {
    r = std::abs(violation);
  } else if (violation < 0) {
    r = -violation;
  }
  return r * residual_scale;
}

}  // namespace filosim

#pragma once
// Warm starting (docs/scene-format.md, solver.warm_start; docs/architecture.md, "Response"): the
// impulses of the last step, by row key, give the next step's PGS its starting λ for the rows that
// persist (same primitive pair, same root row). Rows are matched by ConstraintKey only; a key
// should be unique within one step (if not, the last row with it is remembered).
#include <span>
#include <unordered_map>

#include "common/types.h"
#include "mechanics/constraint_row.h"

namespace filosim {

class ImpulseMemory {
 public:
  /// Forgets the previous step and remembers λ [pN·s] of `rows` (one entry per row).
  void remember(std::span<const ConstraintRow> rows, const Eigen::Ref<const VecX>& impulse);

  /// λ to start from for `rows`: the remembered impulse of a persisting key, 0 for a new one.
  /// `matched` (if given) receives the number of persisting rows.
  VecX starting_impulse(std::span<const ConstraintRow> rows, Eigen::Index* matched = nullptr) const;

  void clear() { last_.clear(); }
  std::size_t size() const { return last_.size(); }

  // ---- Run state: checkpoint and resume (common/state_archive.h) --------------------------
  /// Visits the remembered impulses (lookups by key do not depend on the map's order).
  template <class Archive>
  void persist_run_state(Archive& archive) {
    archive(last_);
  }
  // ---- end of run state --------------------------------------------------------------------

 private:
  std::unordered_map<ConstraintKey, double, ConstraintKeyHash> last_;
};

}  // namespace filosim

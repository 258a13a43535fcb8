#include "mechanics/constraint_warm_start.h"

#include <stdexcept>
#include <string>

namespace filosim {

void ImpulseMemory::remember(std::span<const ConstraintRow> rows,
                             const Eigen::Ref<const VecX>& impulse) {
  if (impulse.size() != static_cast<Eigen::Index>(rows.size())) {
    throw std::invalid_argument("ImpulseMemory::remember: " + std::to_string(impulse.size()) +
                                " impulses for " + std::to_string(rows.size()) + " rows");
  }
  last_.clear();
  last_.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    last_[rows[i].key] = impulse[static_cast<Eigen::Index>(i)];
  }
}

VecX ImpulseMemory::starting_impulse(std::span<const ConstraintRow> rows,
                                     Eigen::Index* matched) const {
  VecX lambda = VecX::Zero(static_cast<Eigen::Index>(rows.size()));
  Eigen::Index found = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto it = last_.find(rows[i].key);
    if (it == last_.end()) continue;
    lambda[static_cast<Eigen::Index>(i)] = it->second;
    ++found;
  }
  if (matched != nullptr) *matched = found;
  return lambda;
}

}  // namespace filosim

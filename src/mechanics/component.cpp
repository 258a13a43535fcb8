#include "mechanics/component.h"

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <atomic>

namespace filosim {

const char* to_string(StepStatus s) {
  switch (s) {
    case StepStatus::ok: return "ok";
    case StepStatus::not_positive_definite: return "system matrix not positive definite";
    case StepStatus::not_finite: return "NaN or Inf in the system";
  }
  return "?";
}

void for_each_component(std::size_t count, const std::function<void(std::size_t)>& task) {
  // Each worker, the caller among them, takes the next index until none is left: the heavy
  // first indices (the bodies) start at once on different threads, and whoever finishes first
  // takes the rest. A thread out of indices helps the others' own parallel loops.
  std::atomic<std::size_t> next{0};
  const auto take = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < count;) task(i);
  };
  const auto helpers =
      std::min<std::size_t>(static_cast<std::size_t>(tbb::this_task_arena::max_concurrency()),
                            count) -
      (count > 0 ? 1 : 0);
  tbb::task_group group;
  for (std::size_t h = 0; h < helpers; ++h) group.run(take);
  try {
    take();
  } catch (...) {
    next = count;  // the helpers stop after their current index
    group.wait();
    throw;
  }
  group.wait();
}

VecX Component::velocity_change(const Eigen::Ref<const VecX>& generalized_impulse) const {
  VecX dv(dof_count());
  solve(generalized_impulse, dv);
  return dv;
}

void Component::apply_impulse(const Eigen::Ref<const VecX>& generalized_impulse) {
  apply_velocity_change(velocity_change(generalized_impulse));
}

MatX Component::compliance(const SparseRowMatrix& rows) const {
  const MatX rhs = MatX(rows.transpose());
  MatX response(rhs.rows(), rhs.cols());
  solve(rhs, response);
  return rows * response;
}

}  // namespace filosim

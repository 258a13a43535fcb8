#include "mechanics/component.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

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
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, count, 1),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) task(i);
      },
      tbb::simple_partitioner{});
}

MatX Component::compliance(const SparseRowMatrix& rows) const {
  const MatX rhs = MatX(rows.transpose());
  MatX response(rhs.rows(), rhs.cols());
  solve(rhs, response);
  return rows * response;
}

}  // namespace filosim

#include "mechanics/component.h"

namespace filosim {

const char* to_string(StepStatus s) {
  switch (s) {
    case StepStatus::ok: return "ok";
    case StepStatus::not_positive_definite: return "system matrix not positive definite";
    case StepStatus::not_finite: return "NaN or Inf in the system";
  }
  return "?";
}

MatX Component::compliance(const SparseRowMatrix& rows) const {
  const MatX rhs = MatX(rows.transpose());
  MatX response(rhs.rows(), rhs.cols());
  solve(rhs, response);
  return rows * response;
}

}  // namespace filosim

#include "tet_test_static.h"

#include <stdexcept>
#include <vector>

#include "mechanics/sparse_cholesky.h"

namespace filosim::test {

VecX solve_linear_static(const TetBody& body, const VecX& prescribed, const VecX& load) {
  const Eigen::SparseMatrix<double> k = body.stiffness_matrix();
  const Eigen::Index nodes = body.node_count();
  VecX u_core = VecX::Zero(3 * nodes);
  for (const Eigen::Index i : body.core_nodes())
    u_core.segment<3>(3 * i) = prescribed.segment<3>(3 * i);
  const VecX rhs_full = load - k * u_core;
  const auto dof = [&](Eigen::Index full) {
    const Eigen::Index d = body.dof_index(full / 3);
    return d < 0 ? -1 : d + full % 3;
  };
  std::vector<Eigen::Triplet<double>> t;
  for (Eigen::Index col = 0; col < k.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(k, col); it; ++it) {
      const Eigen::Index r = dof(it.row()), c = dof(col);
      if (r >= 0 && c >= 0 && r <= c)
        t.emplace_back(static_cast<int>(r), static_cast<int>(c), it.value());
    }
  }
  const Eigen::Index n = body.dof_count();
  SparseUpper upper(n, n);
  upper.setFromTriplets(t.begin(), t.end());
  upper.makeCompressed();
  VecX rhs(n);
  for (Eigen::Index full = 0; full < 3 * nodes; ++full) {
    if (dof(full) >= 0) rhs[dof(full)] = rhs_full[full];
  }
  SparseCholesky cholesky;
  cholesky.analyze(upper);
  if (cholesky.factorize(upper) != CholeskyStatus::ok) {
    throw std::runtime_error("solve_linear_static: stiffness not positive definite");
  }
  const VecX u_free = cholesky.solve(rhs);
  VecX u = u_core;
  for (Eigen::Index full = 0; full < 3 * nodes; ++full) {
    if (dof(full) >= 0) u[full] = u_free[dof(full)];
  }
  return u;
}

}  // namespace filosim::test

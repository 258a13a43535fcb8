#include "support/finite_difference.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace filosim::test {

MatX finite_difference_jacobian(const std::function<VecX(const VecX&)>& f, Eigen::Index n,
                                double step) {
  MatX jacobian;
  VecX delta = VecX::Zero(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    delta[j] = step;
    const VecX plus = f(delta);
    delta[j] = -step;
    const VecX minus = f(delta);
    delta[j] = 0.0;
    if (j == 0) jacobian.resize(plus.size(), n);
    jacobian.col(j) = (plus - minus) / (2.0 * step);
  }
  return jacobian;
}

::testing::AssertionResult matrices_near(const MatX& actual, const MatX& expected,
                                         double tolerance) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) {
    return ::testing::AssertionFailure() << "shape " << actual.rows() << "x" << actual.cols()
                                         << " vs " << expected.rows() << "x" << expected.cols();
  }
  double worst = 0.0;
  Eigen::Index wi = 0, wj = 0;
  for (Eigen::Index j = 0; j < actual.cols(); ++j) {
    for (Eigen::Index i = 0; i < actual.rows(); ++i) {
      const double a = actual(i, j), b = expected(i, j);
      const double scale = std::max({std::abs(a), std::abs(b), 1.0});
      const double err = std::abs(a - b) / scale;
      if (!(err <= worst)) {  // NaN counts as worst
        worst = err;
        wi = i;
        wj = j;
        if (std::isnan(err)) break;
      }
    }
  }
  if (worst <= tolerance) return ::testing::AssertionSuccess();
  std::ostringstream out;
  out.precision(12);
  out << "worst entry (" << wi << ", " << wj << "): " << actual(wi, wj) << " vs expected "
      << expected(wi, wj) << ", relative error " << worst << " > " << tolerance;
  return ::testing::AssertionFailure() << out.str();
}

::testing::AssertionResult gradient_matches_finite_differences(
    const std::function<double(const VecX&)>& energy, const VecX& gradient, double step,
    double tolerance) {
  const auto as_vector = [&](const VecX& delta) { return VecX::Constant(1, energy(delta)); };
  const MatX fd = finite_difference_jacobian(as_vector, gradient.size(), step);
  return matrices_near(gradient.transpose(), fd, tolerance);
}

::testing::AssertionResult jacobian_matches_finite_differences(
    const std::function<VecX(const VecX&)>& f, const MatX& jacobian, double step,
    double tolerance) {
  const MatX fd = finite_difference_jacobian(f, jacobian.cols(), step);
  return matrices_near(jacobian, fd, tolerance);
}

}  // namespace filosim::test

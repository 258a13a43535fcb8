#include "support/elastica.h"

#include <cmath>

namespace filosim::test {

// EI θ'' = −P cos θ, θ(0) = 0, θ'(L) = 0, shot on θ'(0) by bisection (θ'(L) < 0 at θ'(0) = 0
// and >= 0 at θ'(0) = α/L), RK4 in arc length.
Eigen::Vector2d elastica_tip(double alpha) {
  const auto shoot = [alpha](double curvature0, Eigen::Vector2d* tip) {
    Eigen::Vector4d y(0, curvature0, 0, 0);  // θ, θ', x, y
    const auto rhs = [alpha](const Eigen::Vector4d& y) {
      return Eigen::Vector4d(y(1), -alpha * std::cos(y(0)), std::cos(y(0)), std::sin(y(0)));
    };
    const int n = 4000;
    const double ds = 1.0 / n;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector4d k1 = rhs(y), k2 = rhs(y + ds / 2 * k1), k3 = rhs(y + ds / 2 * k2),
                            k4 = rhs(y + ds * k3);
      y += ds / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    if (tip) *tip = y.tail<2>();
    return y(1);
  };
  double lo = 0.0, hi = alpha;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (shoot(mid, nullptr) < 0 ? lo : hi) = mid;
  }
  Eigen::Vector2d tip;
  shoot(0.5 * (lo + hi), &tip);
  return tip;
}

}  // namespace filosim::test

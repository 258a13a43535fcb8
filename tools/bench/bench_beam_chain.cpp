// Step time of one filopodium beam chain versus its node count, 10 → 10,000 nodes.
//
// A step is what the stepper does to a clamped filopodium: free motion (assemble the elements,
// block Thomas factorisation and solve), the compliance of the 6 root rows from that
// factorisation, and the root impulse. All of it is O(n); the benchmark fits t ∝ n^p by least
// squares on log t against log n and prints p, with each size's time relative to the smallest
// chain measured in the same run. It asserts nothing.
//
//   cmake --build build/<you> --target bench_beam_chain && build/<you>/bin/bench_beam_chain
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "common/stopwatch.h"
#include "mechanics/beam_chain.h"
#include "mechanics/rotation.h"

namespace {

using namespace filosim;

Material paper_material() {
  Material m;
  m.young_pa = 500e3;
  m.poisson = 0.4;
  m.density_mg_per_um3 = 1e-9;
  m.rayleigh_mass_per_s = 0.1;
  m.rayleigh_stiffness_s = 0.1;
  return m;
}

/// A helix-like chain of n nodes, 0.25 µm segments, turning slowly so that no two elements are
/// alike; node frames along the chords' mean.
BeamChain make_chain(int n) {
  Mat3X x(3, n);
  std::vector<Quat> q(n);
  Vec3 p = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    const Quat frame(Eigen::AngleAxisd(0.01 * i, Vec3::UnitZ()) *
                     Eigen::AngleAxisd(0.003 * i, Vec3::UnitY()));
    q[i] = frame;
    x.col(i) = p;
    p += 0.25 * (frame * Vec3::UnitX());
  }
  return BeamChain(x, q, 0.15, paper_material(), 0.01, 0.01);
}

struct Timing {
  double free_motion_s;  ///< per step
  double step_s;         ///< per step, with root compliance and impulse
};

Timing time_steps(int n) {
  BeamChain chain = make_chain(n);
  chain.set_tip_force(Vec3(0, 0, 1.0));
  SparseRows rows(6, chain.dof_count());
  for (int r = 0; r < 6; ++r) rows.insert(r, r) = 1.0;
  VecX impulse = VecX::Zero(chain.dof_count());
  const Vec3 root_x = chain.positions().col(0);
  const Quat root_q = chain.rotations()[0];
  const auto step = [&](double* free_time) {
    Stopwatch watch;
    if (chain.free_motion(0.01) != StepStatus::ok) std::fprintf(stderr, "step failed\n");
    if (free_time) *free_time += watch.seconds();
    Vec6 violation;
    violation << chain.positions().col(0) - root_x,
        rotation_difference(chain.rotations()[0], root_q);
    const Mat6 w = 0.01 * chain.compliance(rows);
    impulse.head<6>() = -w.llt().solve(violation);
    chain.apply_impulse(impulse);
  };
  for (int i = 0; i < 2; ++i) step(nullptr);
  // Batches of 10⁵ node-steps; the fastest batch stands for the size (the machine is shared).
  const int per_batch = std::max(3, 100000 / n);
  Timing best{1e300, 1e300};
  for (int batch = 0; batch < 4; ++batch) {
    double free_time = 0.0;
    Stopwatch watch;
    for (int i = 0; i < per_batch; ++i) step(&free_time);
    best.step_s = std::min(best.step_s, watch.seconds() / per_batch);
    best.free_motion_s = std::min(best.free_motion_s, free_time / per_batch);
  }
  return best;
}

/// Least-squares slope of log t against log n over sizes[first..].
double exponent(const std::vector<int>& sizes, const std::vector<double>& t, std::size_t first) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double m = static_cast<double>(sizes.size() - first);
  for (std::size_t i = first; i < sizes.size(); ++i) {
    const double lx = std::log(sizes[i]), ly = std::log(t[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

}  // namespace

int main() {
  const std::vector<int> sizes = {10, 30, 100, 300, 1000, 3000, 10000};
  std::vector<double> free_motion, step;
  std::printf("%8s %14s %14s %16s\n", "nodes", "step / step10", "free / free10", "per node / n=10");
  for (const int n : sizes) {
    const Timing t = time_steps(n);
    free_motion.push_back(t.free_motion_s);
    step.push_back(t.step_s);
    std::printf("%8d %14.2f %14.2f %16.3f\n", n, step.back() / step.front(),
                free_motion.back() / free_motion.front(),
                (step.back() / n) / (step.front() / sizes.front()));
  }
  std::printf("(for scale: %.2f us per node and step at n = %d)\n",
              1e6 * step.back() / sizes.back(), sizes.back());
  std::printf("fitted exponent p of t ∝ n^p (1 = linear):\n");
  std::printf("  full step,   all sizes: %.3f   n >= 100: %.3f\n", exponent(sizes, step, 0),
              exponent(sizes, step, 2));
  std::printf("  free motion, all sizes: %.3f   n >= 100: %.3f\n", exponent(sizes, free_motion, 0),
              exponent(sizes, free_motion, 2));
  return 0;
}

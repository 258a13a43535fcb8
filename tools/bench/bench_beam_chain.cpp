// Step time of one filopodium beam chain versus its node count, 10 → 10,000 nodes.
//
// A step is what the stepper does to a clamped filopodium: free motion (assemble the elements,
// block Thomas factorisation and solve), the compliance of the 6 root rows from that
// factorisation, and the root impulse. All of it is O(n); the benchmark fits t ∝ n^p by least
// squares on log t against log n and prints p, with each size's time relative to the smallest
// chain measured in the same run. Times are this thread's CPU time (the machine is shared).
// It asserts nothing.
//
//   cmake --build build/<you> --target bench_beam_chain && build/<you>/bin/bench_beam_chain
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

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
  return BeamChain(x, q, 0.15, paper_material(), BeamChainSettings{});
}

/// CPU seconds of this thread: the machine is shared, and wall time would count the others.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// A clamped chain being stepped: free motion, root compliance, root impulse.
class SteppedChain {
 public:
  explicit SteppedChain(int n)
      : chain_(make_chain(n)),
        rows_(6, chain_.dof_count()),
        impulse_(VecX::Zero(chain_.dof_count())) {
    chain_.set_tip_force(Vec3(0, 0, 1.0));
    for (int r = 0; r < 6; ++r) rows_.insert(r, r) = 1.0;
    root_x_ = chain_.positions().col(0);
    root_q_ = chain_.rotations()[0];
  }

  /// Runs `steps` steps; returns (CPU seconds of the free motions, CPU seconds in all).
  std::pair<double, double> run(int steps) {
    double free_time = 0.0;
    const double start = cpu_seconds();
    for (int i = 0; i < steps; ++i) {
      const double before = cpu_seconds();
      if (chain_.free_motion() != StepStatus::ok) std::fprintf(stderr, "step failed\n");
      free_time += cpu_seconds() - before;
      Vec6 violation;
      violation << chain_.positions().col(0) - root_x_,
          rotation_difference(chain_.rotations()[0], root_q_);
      const Mat6 w = 0.01 * chain_.compliance(rows_);
      impulse_.head<6>() = -w.llt().solve(violation);
      chain_.apply_impulse(impulse_);
    }
    return {free_time, cpu_seconds() - start};
  }

 private:
  BeamChain chain_;
  SparseRowMatrix rows_;
  VecX impulse_;
  Vec3 root_x_;
  Quat root_q_;
};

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
  std::vector<SteppedChain> chains;
  for (const int n : sizes) chains.emplace_back(n);
  for (SteppedChain& c : chains) c.run(2);  // warm-up
  // Rounds over all sizes, 10⁵ node-steps per size and round; the fastest round stands for the
  // size, so a busy spell slows no size alone.
  std::vector<double> free_motion(sizes.size(), 1e300), step(sizes.size(), 1e300);
  for (int round = 0; round < 5; ++round) {
    for (std::size_t k = 0; k < sizes.size(); ++k) {
      const int steps = std::max(3, 100000 / sizes[k]);
      const auto [free_time, total] = chains[k].run(steps);
      free_motion[k] = std::min(free_motion[k], free_time / steps);
      step[k] = std::min(step[k], total / steps);
    }
  }
  std::printf("%8s %14s %14s %16s\n", "nodes", "step / step10", "free / free10", "per node / n=10");
  for (std::size_t k = 0; k < sizes.size(); ++k)
    std::printf("%8d %14.2f %14.2f %16.3f\n", sizes[k], step[k] / step[0],
                free_motion[k] / free_motion[0], (step[k] / sizes[k]) / (step[0] / sizes[0]));
  std::printf("(for scale: %.2f us of CPU per node and step at n = %d)\n",
              1e6 * step.back() / sizes.back(), sizes.back());
  std::printf("fitted exponent p of t ∝ n^p (1 = linear):\n");
  std::printf("  full step,   all sizes: %.3f   n >= 100: %.3f\n", exponent(sizes, step, 0),
              exponent(sizes, step, 2));
  std::printf("  free motion, all sizes: %.3f   n >= 100: %.3f\n", exponent(sizes, free_motion, 0),
              exponent(sizes, free_motion, 2));
  return 0;
}

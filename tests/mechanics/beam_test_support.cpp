#include "beam_test_support.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>

#include "mechanics/rotation.h"

namespace filosim::test {

Material paper_filopodium_material() {
  Material m;
  m.name = "filopodium";
  m.young_pa = 500e3;
  m.poisson = 0.4;
  m.density_mg_per_um3 = 1e-9;
  m.rayleigh_mass_per_s = 0.1;
  m.rayleigh_stiffness_s = 0.1;
  return m;
}

ChainShape straight_chain(int n_elements, double segment_um) {
  ChainShape c;
  c.positions.resize(3, n_elements + 1);
  for (int i = 0; i <= n_elements; ++i) c.positions.col(i) = Vec3(i * segment_um, 0, 0);
  c.rotations.assign(n_elements + 1, Quat::Identity());
  return c;
}

ChainShape arc_chain(int n_elements, double segment_um, double total_turn_rad) {
  ChainShape c;
  c.positions.resize(3, n_elements + 1);
  c.positions.col(0).setZero();
  const double turn = total_turn_rad / n_elements;
  for (int i = 0; i < n_elements; ++i) {
    // The chord of element i points halfway between the tangents at its ends.
    const double chord_angle = (i + 0.5) * turn;
    c.positions.col(i + 1) =
        c.positions.col(i) + segment_um * Vec3(std::cos(chord_angle), std::sin(chord_angle), 0);
  }
  for (int i = 0; i <= n_elements; ++i)
    c.rotations.emplace_back(Eigen::AngleAxisd(i * turn, Vec3::UnitZ()));
  return c;
}

BeamElementState perturbed(const BeamElementState& s, const VecX& delta) {
  BeamElementState p;
  p.xa = s.xa + delta.segment<3>(0);
  p.qa = rotate_spatially(s.qa, delta.segment<3>(3));
  p.xb = s.xb + delta.segment<3>(6);
  p.qb = rotate_spatially(s.qb, delta.segment<3>(9));
  return p;
}

Quat random_rotation(RandomStream& rng, double max_angle_rad) {
  return Quat(Eigen::AngleAxisd(rng.uniform(0.0, max_angle_rad), rng.unit_vector()));
}

BeamElementState moved_rigidly(const BeamElementState& s, const Quat& rotation, const Vec3& shift) {
  return {rotation * s.xa + shift, rotation * s.qa, rotation * s.xb + shift, rotation * s.qb};
}

}  // namespace filosim::test

namespace filosim::test {

StepStatus step_clamped(BeamChain& chain, double h, const Vec3& root_x, const Quat& root_q) {
  const StepStatus status = chain.free_motion();
  if (status != StepStatus::ok) return status;
  Vec6 violation;
  violation << chain.positions().col(0) - root_x, rotation_difference(chain.rotations()[0], root_q);
  SparseRowMatrix rows(6, chain.dof_count());
  for (int r = 0; r < 6; ++r) rows.insert(r, r) = 1.0;
  const Mat6 w = h * chain.compliance(rows);
  const Vec6 lambda = -w.llt().solve(violation);
  VecX impulse = VecX::Zero(chain.dof_count());
  impulse.head<6>() = lambda;
  chain.apply_impulse(impulse);
  return StepStatus::ok;
}

int relax_clamped(BeamChain& chain, double h, double tolerance_um, double tolerance_rad,
                  int max_steps) {
  const Vec3 root_x = chain.positions().col(0);
  const Quat root_q = chain.rotations()[0];
  for (int step = 1; step <= max_steps; ++step) {
    const Mat3X x = chain.positions();
    const std::vector<Quat> q = chain.rotations();
    if (step_clamped(chain, h, root_x, root_q) != StepStatus::ok) return -1;
    double turn = 0.0;
    for (Eigen::Index i = 0; i < chain.node_count(); ++i)
      turn = std::max(turn, rotation_difference(chain.rotations()[i], q[i]).norm());
    const double move = (chain.positions() - x).colwise().norm().maxCoeff();
    if (move < tolerance_um && turn < tolerance_rad) return step;
  }
  return -1;
}

namespace {

/// Residual f_ext + f_el and consistent tangent −∂(f_el)/∂δ of the whole chain, dense.
void assemble_consistent(const BeamChain& chain, const Matrix6X& loads, VecX& residual,
                         MatX& tangent) {
  const Eigen::Index n = chain.node_count();
  residual = Eigen::Map<const VecX>(loads.data(), 6 * n);
  tangent = MatX::Zero(6 * n, 6 * n);
  for (Eigen::Index e = 0; e + 1 < n; ++e) {
    const BeamElementState s{chain.positions().col(e), chain.rotations()[e],
                             chain.positions().col(e + 1), chain.rotations()[e + 1]};
    residual.segment<12>(6 * e) -= beam_energy_gradient(chain.elements()[e], s);
    tangent.block<12, 12>(6 * e, 6 * e) += beam_consistent_stiffness(chain.elements()[e], s);
  }
}

}  // namespace

double solve_static_clamped(BeamChain& chain, int load_steps) {
  const Eigen::Index n = chain.node_count(), free = 6 * (n - 1);
  const Matrix6X loads = chain.external_loads();
  const double tolerance = 1e-10 * std::max(loads.norm(), 1e-6);
  Mat3X x = chain.positions();
  std::vector<Quat> q = chain.rotations();
  VecX residual;
  MatX tangent;
  double norm = 0.0;
  for (int step = 1; step <= load_steps; ++step) {
    const Matrix6X scaled = loads * (double(step) / load_steps);
    for (int iteration = 0; iteration < 50; ++iteration) {
      assemble_consistent(chain, scaled, residual, tangent);
      norm = residual.tail(free).norm();
      if (norm < tolerance) break;
      // f(δ) ≈ r − K_c δ = 0.
      const VecX delta =
          tangent.bottomRightCorner(free, free).partialPivLu().solve(residual.tail(free));
      for (Eigen::Index i = 1; i < n; ++i) {
        x.col(i) += delta.segment<3>(6 * (i - 1));
        q[i] = rotate_spatially(q[i], delta.segment<3>(6 * (i - 1) + 3));
      }
      chain.set_state(x, q, Matrix6X::Zero(6, n));
    }
  }
  return norm;
}

}  // namespace filosim::test

#include "mechanics/tet_body.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>

#include "common/error.h"
#include "mechanics/preconditioned_cg.h"
#include "mechanics/tet_core.h"
#include "mechanics/tet_mass.h"
#include "mechanics/tet_slowest_mode.h"

namespace filosim {

namespace {

std::vector<TetRestData> rest_data(const TetMesh& mesh) {
  std::vector<TetRestData> rest;
  rest.reserve(static_cast<size_t>(mesh.tet_count()));
  for (Eigen::Index e = 0; e < mesh.tet_count(); ++e) {
    Mat34 x;
    for (int a = 0; a < 4; ++a) {
      const Eigen::Index i = mesh.tets(a, e);
      if (i < 0 || i >= mesh.node_count()) {
        std::ostringstream msg;
        msg << "tetrahedron " << e << " refers to node " << i << " of " << mesh.node_count();
        throw NumericalError(msg.str());
      }
      x.col(a) = mesh.rest_positions.col(i);
    }
    try {
      rest.push_back(tet_rest_data(x));
    } catch (const NumericalError& error) {
      std::ostringstream msg;
      msg << "tetrahedron " << e << ": " << error.what();
      throw NumericalError(msg.str());
    }
  }
  return rest;
}

std::vector<Eigen::Index> free_indices(Eigen::Index node_count,
                                       const std::vector<Eigen::Index>& core_nodes) {
  std::vector<Eigen::Index> index(static_cast<size_t>(node_count), 0);
  for (const Eigen::Index i : core_nodes) {
    if (i < 0 || i >= node_count || index[static_cast<size_t>(i)] < 0) {
      std::ostringstream msg;
      msg << "core node " << i << " is out of range or repeated (" << node_count << " nodes)";
      throw NumericalError(msg.str());
    }
    index[static_cast<size_t>(i)] = -1;
  }
  Eigen::Index next = 0;
  for (Eigen::Index& f : index) f = f < 0 ? -1 : next++;
  return index;
}

// Per node, its (tetrahedron, local node) pairs as 4 e + a, ascending (CSR: begin, list).
void node_incidences(const Mat4Xi& tets, Eigen::Index node_count, std::vector<int>& begin,
                     std::vector<int>& list) {
  std::vector<std::pair<Eigen::Index, int>> incidence;
  for (Eigen::Index e = 0; e < tets.cols(); ++e) {
    for (int a = 0; a < 4; ++a) incidence.emplace_back(tets(a, e), static_cast<int>(4 * e + a));
  }
  std::sort(incidence.begin(), incidence.end());
  begin.assign(static_cast<size_t>(node_count) + 1, 0);
  list.clear();
  for (const auto& [node, code] : incidence) {
    ++begin[static_cast<size_t>(node) + 1];
    list.push_back(code);
  }
  for (size_t i = 0; i + 1 < begin.size(); ++i) begin[i + 1] += begin[i];
}

// The parameters lame_parameters() does not check.
void check_parameters(const Material& material, const TetBodySettings& settings) {
  if (!(material.density_mg_per_um3 > 0.0) || !(material.rayleigh_mass_per_s >= 0.0) ||
      !(material.rayleigh_stiffness_s >= 0.0) || !(settings.time_step_s > 0.0) ||
      !(settings.min_mass_ratio >= 0.0) || !(settings.min_damping_ratio >= 0.0) ||
      !(settings.free_motion_tolerance > 0.0 && settings.free_motion_tolerance < 1.0)) {
    std::ostringstream msg;
    msg << "tet body needs density > 0, Rayleigh coefficients >= 0, h > 0, a mass ratio >= 0, "
        << "a damping ratio >= 0 and a free-motion tolerance in (0, 1), got "
        << material.density_mg_per_um3 << " mg/um^3, " << material.rayleigh_mass_per_s << " 1/s, "
        << material.rayleigh_stiffness_s << " s, " << settings.time_step_s << " s, "
        << settings.min_mass_ratio << ", " << settings.min_damping_ratio << ", "
        << settings.free_motion_tolerance;
    throw NumericalError(msg.str());
  }
}

Eigen::Map<const VecX> flat(const Mat3X& m) { return {m.data(), m.size()}; }

}  // namespace

TetBody::TetBody(TetMesh mesh, const Material& material, const TetBodySettings& settings)
    : mesh_(std::move(mesh)),
      lame_(lame_parameters(material.young_pa, material.poisson)),
      rayleigh_mass_per_s_(material.rayleigh_mass_per_s),
      rayleigh_stiffness_s_(material.rayleigh_stiffness_s),
      time_step_s_(settings.time_step_s),
      rest_(rest_data(mesh_)),
      pattern_(mesh_.tets, mesh_.node_count()),
      core_nodes_(settings.core_nodes),
      free_index_(free_indices(mesh_.node_count(), core_nodes_)),
      system_(pattern_, free_index_),
      compliance_mode_(settings.compliance),
      free_motion_tolerance_(settings.free_motion_tolerance) {
  check_parameters(material, settings);
  for (Eigen::Index i = 0; i < mesh_.node_count(); ++i) {
    if (pattern_.diagonal(i) < 0) {
      std::ostringstream msg;
      msg << "node " << i << " belongs to no tetrahedron";
      throw NumericalError(msg.str());
    }
  }
  free_node_count_ = mesh_.node_count() - static_cast<Eigen::Index>(core_nodes_.size());

  node_incidences(mesh_.tets, mesh_.node_count(), incidence_begin_, incidences_);
  for (Eigen::Index e = 0; e < mesh_.tet_count(); ++e) {
    for (int a = 0; a < 4; ++a) {
      if (free_index_[static_cast<size_t>(mesh_.tets(a, e))] < 0) {
        core_tets_.push_back(static_cast<int>(e));
        break;
      }
    }
  }

  positions_ = mesh_.rest_positions;
  velocities_ = Mat3X::Zero(3, mesh_.node_count());
  external_forces_ = Mat3X::Zero(3, mesh_.node_count());
  rest_centroid_ = tet_mesh_centroid(mesh_);
  set_core_target(rest_centroid_);
  core_reaction_impulses_ = VecX::Zero(3 * static_cast<Eigen::Index>(core_nodes_.size()));

  // The floor needs the rest stiffness diagonal; A's pattern is analysed once here.
  update_element_state();
  pattern_.assemble(rest_, state_.rotated_gradients, lame_, blocks_);
  VecX stiffness_diagonal(mesh_.node_count());
  for (Eigen::Index i = 0; i < mesh_.node_count(); ++i) {
    stiffness_diagonal[i] =
        blocks_[static_cast<size_t>(pattern_.diagonal(i))].diagonal().maxCoeff();
  }
  masses_ = tet_lumped_masses(mesh_.tets, rest_, mesh_.node_count(), material.density_mg_per_um3);
  const VecX physical = masses_;
  raised_count_ =
      apply_mass_floor(masses_, stiffness_diagonal, settings.min_mass_ratio, settings.time_step_s);
  if (!core_nodes_.empty()) lower_mass_floor(physical, settings.min_damping_ratio);
  cholesky_.analyze(system_.matrix());
  if (compliance_mode_ == ComplianceMode::warped) {
    rest_blocks_ = blocks_;
    factorize_rest_system(settings.time_step_s);
    update_node_rotations();
  }
}

void TetBody::lower_mass_floor(const VecX& physical, double min_damping_ratio) {
  system_.fill(blocks_, masses_, 0.0, 1.0);  // K over the free DoFs
  BodyModeSolver modes(system_.matrix());
  const auto per_dof = [&](const VecX& node_masses) {
    VecX m(dof_count());
    for (Eigen::Index i = 0; i < node_count(); ++i)
      if (const Eigen::Index d = dof_index(i); d >= 0) m.segment<3>(d).setConstant(node_masses[i]);
    return m;
  };
  if (min_damping_ratio > 0) {
    const BodyFloorScale s =
        body_floor_scale(modes, per_dof(physical), per_dof(masses_), rayleigh_mass_per_s_,
                         rayleigh_stiffness_s_, min_damping_ratio);
    floor_scale_ = s.scale;
    slowest_mode_ = s.mode;
    masses_ = physical + floor_scale_ * (masses_ - physical);
    if (floor_scale_ == 0) raised_count_ = 0;
  } else if (const std::optional<double> lambda = modes.lowest_eigenvalue(per_dof(masses_))) {
    slowest_mode_ = rayleigh_mode(*lambda, rayleigh_mass_per_s_, rayleigh_stiffness_s_);
  }
}

void TetBody::factorize_rest_system(double h) {
  system_.fill(rest_blocks_, masses_, 1.0 + h * rayleigh_mass_per_s_,
               h * rayleigh_stiffness_s_ + h * h);
  rest_compliance_.factorize(system_.matrix());
  rest_step_s_ = h;
}

void TetBody::update_node_rotations() {
  node_rotations_.resize(static_cast<size_t>(free_node_count_));
  tbb::parallel_for(
      tbb::blocked_range<Eigen::Index>(0, node_count()),
      [&](const tbb::blocked_range<Eigen::Index>& range) {
        for (Eigen::Index i = range.begin(); i != range.end(); ++i) {
          const Eigen::Index d = dof_index(i);
          if (d < 0) continue;
          Mat3 sum = Mat3::Zero();
          for (int k = incidence_begin_[static_cast<size_t>(i)];
               k < incidence_begin_[static_cast<size_t>(i) + 1]; ++k) {
            sum +=
                state_.polar[static_cast<size_t>(incidences_[static_cast<size_t>(k)] / 4)].rotation;
          }
          node_rotations_[static_cast<size_t>(d / 3)] = polar_rotation(sum).rotation;
        }
      });
}

void TetBody::rotate_free(Eigen::Ref<MatX> v, bool transpose) const {
  for (Eigen::Index f = 0; f < free_node_count_; ++f) {
    const Mat3& r = node_rotations_[static_cast<size_t>(f)];
    if (transpose) {
      v.middleRows<3>(3 * f) = (r.transpose() * v.middleRows<3>(3 * f)).eval();
    } else {
      v.middleRows<3>(3 * f) = (r * v.middleRows<3>(3 * f)).eval();
    }
  }
}

void TetBody::warped_solve(const Eigen::Ref<const MatX>& rhs, Eigen::Ref<MatX> out) const {
  MatX rotated = rhs;
  rotate_free(rotated, /*transpose=*/true);
  rest_compliance_.solve(rotated, out);
  rotate_free(out, /*transpose=*/false);
}

void TetBody::warped_precondition(const VecX& r, VecX& out) const {
  VecX rotated = r;
  rotate_free(rotated, /*transpose=*/true);
  out.resize(r.size());
  rest_compliance_.approximate_solve(rotated, out);
  rotate_free(out, /*transpose=*/false);
}

StepStatus TetBody::solve_free_motion(const VecX& b_free, double alpha, double beta,
                                      VecX& dv_free) {
  const auto factor_and_solve = [&]() {
    if (!assemble_system(alpha, beta)) return StepStatus::not_finite;
    const CholeskyStatus factor_status = cholesky_.factorize(system_.matrix());
    if (factor_status == CholeskyStatus::not_finite) return StepStatus::not_finite;
    if (factor_status != CholeskyStatus::ok) return StepStatus::not_positive_definite;
    last_factorized_ = true;
    dv_free = cholesky_.solve(b_free);
    return StepStatus::ok;
  };
  last_iterations_ = 0;
  last_factorized_ = false;
  if (compliance_mode_ == ComplianceMode::exact) return factor_and_solve();
  // Ã⁻¹ preconditions this step's A (see the header), applied through a float copy of the
  // rest factor: its substitutions, which stream L twice, were more than half of the free
  // motion and take 0.6–0.7 of the time in float. Their relative error (3e-7 on a ball like
  // the paper's bodies) is far below the preconditioner's own misfit (element against node
  // rotations): the paper scenes take the same iterations, and the stopping rule's rᵀ P⁻¹ r
  // reads the float operator as P. The compliance and the correction keep the double factor,
  // so the constraints still hold for the correction applied. The start: the last two steps' Δv
  // extrapolated linearly (Δv changes smoothly from step to step; measured on
  // scenes/validation/accuracy_two_cells.toml at 1e-5: 2.85 iterations per body and step
  // against 3.10 from the last Δv alone). A is applied element by element, never assembled
  // (stiffness_times): the 4–5 products a step takes cost less than forming K's blocks did.
  dv_free = last_free_velocity_change_;
  if (earlier_free_velocity_change_.size() == dv_free.size()) {
    dv_free = 2.0 * last_free_velocity_change_ - earlier_free_velocity_change_;
  }
  const PcgResult pcg = solve_pcg(
      [&](const VecX& v, VecX& out) {
        product_in_.setZero(3 * node_count());
        set_free_part(v, product_in_);
        out = free_part(system_times(product_in_, alpha, beta));
      },
      [&](const VecX& r, VecX& out) { warped_precondition(r, out); }, b_free, dv_free,
      free_motion_tolerance_, free_motion_max_iterations);
  last_iterations_ = pcg.iterations;
  if (!pcg.converged) {
    const StepStatus direct = factor_and_solve();
    if (direct != StepStatus::ok) return direct;
  }
  earlier_free_velocity_change_.swap(last_free_velocity_change_);
  last_free_velocity_change_ = dv_free;
  return StepStatus::ok;
}

void TetBody::evaluate_elements(const Mat3X& x, ElementState& state) const {
  state.polar.resize(rest_.size());
  state.rotated_gradients.resize(rest_.size());
  state.forces.resize(rest_.size());
  state.energies.resize(rest_.size());
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, rest_.size()), [&](const tbb::blocked_range<size_t>& range) {
        for (size_t e = range.begin(); e != range.end(); ++e) {
          const PolarRotation polar =
              polar_rotation(tet_deformation_gradient(rest_[e], element_positions(x, e)));
          state.polar[e] = polar;
          state.rotated_gradients[e] = polar.rotation * rest_[e].shape_gradients;
          state.forces[e] = tet_force(rest_[e], lame_, polar);
          state.energies[e] = tet_energy(rest_[e], lame_, polar);
        }
      });
}

Mat34 TetBody::element_positions(const Mat3X& x, size_t e) const {
  Mat34 xe;
  for (int a = 0; a < 4; ++a) xe.col(a) = x.col(mesh_.tets(a, static_cast<Eigen::Index>(e)));
  return xe;
}

VecX TetBody::gather(const std::vector<Mat34>& per_tet) const {
  // Gathered per node in tetrahedron order, so the sum does not depend on the thread count.
  VecX forces(3 * mesh_.node_count());
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, mesh_.node_count()),
                    [&](const tbb::blocked_range<Eigen::Index>& range) {
                      for (Eigen::Index i = range.begin(); i != range.end(); ++i) {
                        Vec3 sum = Vec3::Zero();
                        for (int k = incidence_begin_[static_cast<size_t>(i)];
                             k < incidence_begin_[static_cast<size_t>(i) + 1]; ++k) {
                          const int code = incidences_[static_cast<size_t>(k)];
                          sum += per_tet[static_cast<size_t>(code / 4)].col(code % 4);
                        }
                        forces.segment<3>(3 * i) = sum;
                      }
                    });
  return forces;
}

VecX TetBody::mass_times(const VecX& v) const {
  VecX out(v.size());
  for (Eigen::Index i = 0; i < mesh_.node_count(); ++i)
    out.segment<3>(3 * i) = masses_[i] * v.segment<3>(3 * i);
  return out;
}

VecX TetBody::system_times(const VecX& dv, double alpha, double beta,
                           const std::vector<int>* tets) const {
  VecX k_dv;
  stiffness_times(dv, k_dv, tets);
  return beta * k_dv + alpha * mass_times(dv);
}

Mat34 TetBody::element_product(const VecX& v, size_t e) const {
  Mat34 ve;
  for (int a = 0; a < 4; ++a) {
    ve.col(a) = v.segment<3>(3 * mesh_.tets(a, static_cast<Eigen::Index>(e)));
  }
  return tet_stiffness_product(state_.rotated_gradients[e], rest_[e].volume_um3, lame_, ve);
}

void TetBody::stiffness_times(const VecX& v, VecX& out, const std::vector<int>* tets) const {
  // Added into the nodes in tetrahedron order, one body on one thread: each node's sum then
  // has stiffness_row's terms in its order (the same bits, any thread count), without a
  // buffer of the elements' products to gather from (0.75 of that time on the paper bodies;
  // the bodies' free motions run side by side, so a body needs no threads of its own).
  out.setZero(v.size());
  const auto each = [&](size_t e) {
    const Mat34 product = element_product(v, e);
    for (int a = 0; a < 4; ++a) {
      out.segment<3>(3 * mesh_.tets(a, static_cast<Eigen::Index>(e))) += product.col(a);
    }
  };
  if (tets == nullptr) {
    for (size_t e = 0; e < rest_.size(); ++e) each(e);
  } else {
    for (const int e : *tets) each(static_cast<size_t>(e));
  }
}

Vec3 TetBody::stiffness_row(const VecX& v, Eigen::Index i) const {
  Vec3 sum = Vec3::Zero();
  for (int k = incidence_begin_[static_cast<size_t>(i)];
       k < incidence_begin_[static_cast<size_t>(i) + 1]; ++k) {
    const int code = incidences_[static_cast<size_t>(k)];
    sum += element_product(v, static_cast<size_t>(code / 4)).col(code % 4);
  }
  return sum;
}

bool TetBody::assemble_system(double alpha, double beta) {
  pattern_.assemble(rest_, state_.rotated_gradients, lame_, blocks_);
  system_.fill(blocks_, masses_, alpha, beta);
  for (Eigen::Index k = 0; k < system_.matrix().nonZeros(); ++k) {
    if (!std::isfinite(system_.matrix().valuePtr()[k])) return false;
  }
  return true;
}

VecX TetBody::free_part(const VecX& full) const {
  VecX free(dof_count());
  for (Eigen::Index i = 0; i < node_count(); ++i) {
    const Eigen::Index d = dof_index(i);
    if (d >= 0) free.segment<3>(d) = full.segment<3>(3 * i);
  }
  return free;
}

void TetBody::set_free_part(const Eigen::Ref<const VecX>& free, VecX& full) const {
  for (Eigen::Index i = 0; i < node_count(); ++i) {
    const Eigen::Index d = dof_index(i);
    if (d >= 0) full.segment<3>(3 * i) = free.segment<3>(d);
  }
}

StepStatus TetBody::free_motion() {
  const double h = time_step_s_;
  // A NaN position need not make the SVD's rotation NaN, so the state itself is checked.
  if (!positions_.allFinite() || !velocities_.allFinite() || !external_forces_.allFinite() ||
      !core_targets_.allFinite()) {
    return StepStatus::not_finite;
  }
  update_element_state();
  if (compliance_mode_ == ComplianceMode::warped) {
    if (h != rest_step_s_) factorize_rest_system(h);
    update_node_rotations();
  }
  const double alpha = 1.0 + h * rayleigh_mass_per_s_;
  const double beta = h * rayleigh_stiffness_s_ + h * h;

  // b = h (f_ext + f_el − D v − h K v), D v + h K v = r_M M v + (r_K + h) K v.
  const VecX v = flat(velocities_);
  VecX kv;
  stiffness_times(v, kv);
  const VecX b = h * (flat(external_forces_) + gather(state_.forces) -
                      rayleigh_mass_per_s_ * mass_times(v) - (rayleigh_stiffness_s_ + h) * kv);

  // The core's velocity change is prescribed; its columns of A move to the right-hand side.
  VecX dv = VecX::Zero(v.size());
  for (size_t c = 0; c < core_nodes_.size(); ++c) {
    const Eigen::Index i = core_nodes_[c];
    dv.segment<3>(3 * i) =
        (core_targets_.col(static_cast<Eigen::Index>(c)) - positions_.col(i)) / h -
        v.segment<3>(3 * i);
  }
  const VecX b_free = free_part(b - system_times(dv, alpha, beta, &core_tets_));
  if (!b_free.allFinite()) return StepStatus::not_finite;
  VecX dv_free;
  const StepStatus solved = solve_free_motion(b_free, alpha, beta, dv_free);
  if (solved != StepStatus::ok) return solved;
  if (!dv_free.allFinite()) return StepStatus::not_finite;
  set_free_part(dv_free, dv);

  // Reactions: what the core rows of A Δv = b lack, A Δv − b over the core nodes (those rows
  // only: the same expression as system_times(), row by row).
  for (size_t c = 0; c < core_nodes_.size(); ++c) {
    const Eigen::Index i = core_nodes_[c];
    core_reaction_impulses_.segment<3>(3 * static_cast<Eigen::Index>(c)) =
        (beta * stiffness_row(dv, i) + alpha * (masses_[i] * dv.segment<3>(3 * i))) -
        b.segment<3>(3 * i);
  }

  velocities_ += Eigen::Map<const Mat3X>(dv.data(), 3, node_count());
  positions_ += h * velocities_;
  for (size_t c = 0; c < core_nodes_.size(); ++c) {
    positions_.col(core_nodes_[c]) = core_targets_.col(static_cast<Eigen::Index>(c));
  }
  state_current_ = false;
  last_step_s_ = h;
  last_beta_ = beta;
  return StepStatus::ok;
}

void TetBody::solve(const Eigen::Ref<const MatX>& rhs, Eigen::Ref<MatX> out) const {
  if (compliance_mode_ == ComplianceMode::warped) {
    warped_solve(rhs, out);
  } else {
    cholesky_.solve(rhs, out);
  }
}

MatX TetBody::compliance(const SparseRowMatrix& rows) const {
  if (compliance_mode_ == ComplianceMode::exact) return cholesky_.inverse_quadratic_form(rows);
  // H Ã⁻¹ Hᵀ = (H R) A₀⁻¹ (H R)ᵀ: each node's three entries of a row rotated by R_iᵀ.
  NodeGroupedRows& rest_rows = rest_frame_rows_;
  rest_rows.clear();
  for (Eigen::Index r = 0; r < rows.rows(); ++r) {
    rest_rows.add_row(rows, r);
    for (int g = rest_rows.begin[static_cast<size_t>(r)]; g < rest_rows.begin.back(); ++g) {
      Vec3& entry = rest_rows.entry[static_cast<size_t>(g)];
      entry =
          node_rotations_[static_cast<size_t>(rest_rows.node[static_cast<size_t>(g)])].transpose() *
          entry;
    }
  }
  return rest_compliance_.quadratic_form(rest_rows);
}

void TetBody::apply_velocity_change(const Eigen::Ref<const VecX>& velocity_change) {
  assert(velocity_change.size() == dof_count() && last_step_s_ > 0.0);
  // The core's reactions below apply K at state_, which must still be the free motion's start
  // (the rotations its reactions were formed with): nothing may evaluate the element state at
  // the moved positions between the free motion and the correction.
  assert(!state_current_);
  VecX dv = VecX::Zero(3 * node_count());
  set_free_part(velocity_change, dv);
  const Eigen::Map<const Mat3X> dv_nodes(dv.data(), 3, node_count());
  velocities_ += dv_nodes;
  positions_ += last_step_s_ * dv_nodes;
  state_current_ = false;
  // The core rows of A Δv = Hᵀλ carry no constraint impulse (H has no core columns): the
  // driver supplies A_cf Δv_f = β K_cf Δv_f, the mass being diagonal.
  for (size_t c = 0; c < core_nodes_.size(); ++c) {
    core_reaction_impulses_.segment<3>(3 * static_cast<Eigen::Index>(c)) +=
        last_beta_ * stiffness_row(dv, core_nodes_[c]);
  }
}

double TetBody::kinetic_energy() const {
  double energy = 0.0;
  for (Eigen::Index i = 0; i < node_count(); ++i) {
    energy += 0.5 * masses_[i] * velocities_.col(i).squaredNorm();
  }
  return energy;
}

double TetBody::elastic_energy() const {
  // The state at these positions is the next free motion's start: evaluated once for both, the
  // elements' energies in its parallel pass, summed here in tetrahedron order.
  update_element_state();
  double energy = 0.0;
  for (const double e : state_.energies) energy += e;
  return energy;
}

void TetBody::update_element_state() const {
  if (state_current_) return;
  evaluate_elements(positions_, state_);
  state_current_ = true;
}

void TetBody::set_positions(const Mat3X& positions_um) {
  assert(positions_um.cols() == node_count());
  positions_ = positions_um;
  state_current_ = false;
}

void TetBody::set_velocities(const Mat3X& velocities_um_per_s) {
  assert(velocities_um_per_s.cols() == node_count());
  velocities_ = velocities_um_per_s;
}

void TetBody::set_external_forces(const Mat3X& forces_pn) {
  assert(forces_pn.cols() == node_count());
  external_forces_ = forces_pn;
}

void TetBody::set_core_target(const Vec3& center_um) {
  core_targets_.resize(3, static_cast<Eigen::Index>(core_nodes_.size()));
  for (size_t c = 0; c < core_nodes_.size(); ++c) {
    core_targets_.col(static_cast<Eigen::Index>(c)) =
        mesh_.rest_positions.col(core_nodes_[c]) + (center_um - rest_centroid_);
  }
}

void TetBody::set_core_target_positions(const Mat3X& positions_um) {
  assert(positions_um.cols() == static_cast<Eigen::Index>(core_nodes_.size()));
  core_targets_ = positions_um;
}

Mat3X TetBody::core_reaction_forces() const {
  const auto count = static_cast<Eigen::Index>(core_nodes_.size());
  if (!(last_step_s_ > 0.0)) return Mat3X::Zero(3, count);
  return Eigen::Map<const Mat3X>(core_reaction_impulses_.data(), 3, count) / last_step_s_;
}

Mat3X TetBody::elastic_forces() const {
  ElementState state;
  evaluate_elements(positions_, state);
  const VecX forces = gather(state.forces);
  return Eigen::Map<const Mat3X>(forces.data(), 3, node_count());
}

Eigen::SparseMatrix<double> TetBody::stiffness_matrix() const {
  ElementState state;
  evaluate_elements(positions_, state);
  std::vector<Mat3> blocks;
  pattern_.assemble(rest_, state.rotated_gradients, lame_, blocks);
  return pattern_.to_sparse(blocks);
}

VecX TetBody::von_mises_stress() const {
  VecX stress(mesh_.tet_count());
  for (Eigen::Index e = 0; e < mesh_.tet_count(); ++e) {
    const auto k = static_cast<size_t>(e);
    stress[e] = tet_von_mises_stress(rest_[k], lame_, element_positions(positions_, k));
  }
  return stress;
}

}  // namespace filosim

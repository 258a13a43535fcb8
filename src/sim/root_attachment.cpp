#include "sim/root_attachment.h"

#include <algorithm>

#include "mechanics/rotation.h"
#include "mechanics/tet_element.h"
#include "mechanics/tet_rotation.h"

namespace filosim {

RootAttachment::RootAttachment(const CellGeometry& cell, const FilopodiumGeometry& f,
                               int body_component, int chain_component)
    : body_component_(body_component),
      chain_component_(chain_component),
      barycentric_(f.root_embedding.barycentric),
      root_tet_(f.root_embedding.tet),
      clamped_(f.root == RootKind::clamped),
      radius_um_(f.radius_um),
      rest_frame_(f.rest_rotations.front()) {
  const Mat4Xi& tets = cell.mesh.tets;
  for (int a = 0; a < 4; ++a) root_nodes_[a] = tets(a, root_tet_);
  if (!clamped_) return;
  double total = 0.0;
  for (Eigen::Index t = 0; t < tets.cols(); ++t) {
    bool shares = false;
    for (int a = 0; a < 4 && !shares; ++a) {
      shares = std::find(root_nodes_.begin(), root_nodes_.end(), tets(a, t)) != root_nodes_.end();
    }
    if (!shares) continue;
    Mat34 x;
    NeighbourTet n;
    for (int a = 0; a < 4; ++a) {
      n.nodes[a] = tets(a, t);
      x.col(a) = cell.mesh.rest_positions.col(tets(a, t));
    }
    const TetRestData rest = tet_rest_data(x);
    n.gradients = rest.shape_gradients;
    n.weight = rest.volume_um3;
    total += rest.volume_um3;
    neighbourhood_.push_back(n);
  }
  for (auto& n : neighbourhood_) n.weight /= total;
  for (const auto& n : neighbourhood_) {
    for (int a = 0; a < 4; ++a) {
      const Vec3 g = n.weight * n.gradients.col(a);
      auto it = std::find_if(node_gradients_.begin(), node_gradients_.end(),
                             [&](const auto& e) { return e.first == n.nodes[a]; });
      if (it == node_gradients_.end()) {
        node_gradients_.emplace_back(n.nodes[a], g);
      } else {
        it->second += g;
      }
    }
  }
  std::sort(node_gradients_.begin(), node_gradients_.end(),
            [](const auto& l, const auto& r) { return l.first < r.first; });
}

Vec3 RootAttachment::root_point(const Mat3X& x) const {
  Vec3 p = Vec3::Zero();
  for (int a = 0; a < 4; ++a) p += barycentric_[a] * x.col(root_nodes_[a]);
  return p;
}

Quat RootAttachment::body_rotation(const Mat3X& x) const {
  Mat3 f = Mat3::Zero();
  for (const auto& n : neighbourhood_) {
    for (int a = 0; a < 4; ++a) f += n.weight * x.col(n.nodes[a]) * n.gradients.col(a).transpose();
  }
  return Quat(polar_rotation(f).rotation);
}

void RootAttachment::append_rows(const TetBody& body, const BeamChain& chain, int block,
                                 std::vector<ConstraintRow>& rows) const {
  const Mat3X& x = body.positions();
  const Vec3 position_violation = chain.positions().col(0) - root_point(x);
  const auto start = [&](int k, double violation, double scale) -> ConstraintRow& {
    ConstraintRow& r = rows.emplace_back();
    r.kind = ConstraintKind::equality;
    r.free_violation = violation;
    r.residual_scale = scale;
    r.block = block;
    r.key = {static_cast<std::uint64_t>(body_component_), static_cast<std::uint64_t>(root_tet_),
             static_cast<std::uint64_t>(chain_component_), 0, static_cast<std::uint32_t>(k)};
    return r;
  };
  // Position rows: v(beam node 0) − Σ_a b_a v(body node a), per world axis.
  for (int k = 0; k < 3; ++k) {
    ConstraintRow& r = start(k, position_violation[k], 1.0);
    r.entries.push_back({chain_component_, k, 1.0});
    for (int a = 0; a < 4; ++a) {
      const Eigen::Index dof = body.dof_index(root_nodes_[a]);
      if (dof >= 0 && barycentric_[a] != 0.0) {
        r.entries.push_back({body_component_, dof + k, -barycentric_[a]});
      }
    }
  }
  if (!clamped_) return;
  // Orientation rows: ω(beam node 0) − ½ curl v of the neighbourhood, per world axis, with the
  // violation log(q_t · (q_body · q_rest)⁻¹) + h ω_free of the beam node: its rotation at the
  // step's start, where it met the constraint, carried on linearly by its free velocity, as the
  // step turns it (BeamChain::advance_from_step_start). Measured at the free rotation instead, a
  // free motion that turns the node by more than π (a lightened filopodium) would be read
  // modulo 2π, and the correction would turn it on to a full turn. The body's gradients are
  // taken in its rotated frame (small strain, any rotation).
  const Quat q_body = body_rotation(x);
  const Vec3 angle_violation =
      rotation_difference(chain.step_start_rotation(0), (q_body * rest_frame_).normalized()) +
      chain.rotation_since_step_start(0);
  const Mat3 r_body = q_body.toRotationMatrix();
  // ω = Σ_node C_node v_node, C_node = ½ [R_b ĝ_node]×.
  std::vector<Mat3> c(node_gradients_.size());
  for (std::size_t i = 0; i < node_gradients_.size(); ++i) {
    c[i] = 0.5 * skew(Vec3(r_body * node_gradients_[i].second));
  }
  for (int k = 0; k < 3; ++k) {
    ConstraintRow& r = start(3 + k, angle_violation[k], radius_um_);
    r.entries.reserve(1 + 2 * node_gradients_.size());  // [·]× has two entries in a row
    r.entries.push_back({chain_component_, 3 + k, 1.0});
    for (std::size_t i = 0; i < node_gradients_.size(); ++i) {
      const Eigen::Index dof = body.dof_index(node_gradients_[i].first);
      if (dof < 0) continue;
      for (int b = 0; b < 3; ++b) {
        if (c[i](k, b) != 0.0) r.entries.push_back({body_component_, dof + b, -c[i](k, b)});
      }
    }
  }
}

double RootAttachment::position_error_um(const TetBody& body, const BeamChain& chain) const {
  return (chain.positions().col(0) - root_point(body.positions())).norm();
}

double RootAttachment::orientation_error_rad(const TetBody& body, const BeamChain& chain) const {
  if (!clamped_) return 0.0;
  const Quat q_body = body_rotation(body.positions());
  return rotation_difference(chain.rotations().front(), (q_body * rest_frame_).normalized()).norm();
}

}  // namespace filosim

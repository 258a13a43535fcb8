#pragma once
// A filopodium's root on its cell body (docs/architecture.md, "Roots"; paper Sect. 2.3): the first
// beam node follows the barycentric point of its embedding tetrahedron (3 equality rows, the
// paper's constraint), and for a clamped root its frame follows the body's local rotation there
// (3 more rows), so the filopodium is clamped rather than a pendulum.
//
// The body's local rotation is the polar rotation of the volume-weighted mean deformation
// gradient of the tetrahedra around the root (those sharing a node with the embedding
// tetrahedron); its rate, linearised, is ω = ½ curl v of the same tetrahedra, which gives the
// orientation rows' entries over the body's nodes. The moment of the root is so spread over
// the root's neighbourhood instead of one node.
#include <utility>
#include <vector>

#include "common/types.h"
#include "geometry/cell_geometry.h"
#include "mechanics/beam_chain.h"
#include "mechanics/constraint_row.h"
#include "mechanics/tet_body.h"

namespace filosim {

class RootAttachment {
 public:
  /// `body_component`, `chain_component`: the components' indices in the step's list.
  RootAttachment(const CellGeometry& cell, const FilopodiumGeometry& filopodium, int body_component,
                 int chain_component);

  /// Appends the root's rows at the current (free) states, as one equality block `block`.
  void append_rows(const TetBody& body, const BeamChain& chain, int block,
                   std::vector<ConstraintRow>& rows) const;

  /// Distance between the first beam node and its root point on the body [µm].
  double position_error_um(const TetBody& body, const BeamChain& chain) const;
  /// Angle between the first beam node's frame and the body's rotated rest frame there [rad]
  /// (0 for a pinned root, which has no orientation constraint).
  double orientation_error_rad(const TetBody& body, const BeamChain& chain) const;

  int row_count() const { return clamped_ ? 6 : 3; }

 private:
  Vec3 root_point(const Mat3X& body_positions) const;
  Quat body_rotation(const Mat3X& body_positions) const;

  struct NeighbourTet {
    std::array<int, 4> nodes;
    Mat34 gradients;  ///< rest shape gradients ∇N_a [1/µm]
    double weight;    ///< rest volume / total rest volume of the neighbourhood
  };

  int body_component_;
  int chain_component_;
  std::array<int, 4> root_nodes_;
  Vec4 barycentric_;
  int root_tet_;
  bool clamped_;
  double radius_um_;
  Quat rest_frame_;  ///< the first beam node's rest rotation
  std::vector<NeighbourTet> neighbourhood_;
  // Per node of the neighbourhood, ascending: Σ w ∇N_a over its tetrahedra, so that a step's
  // orientation entries are ½ [R_b ĝ]× node by node (the rate is linear in the gradients).
  std::vector<std::pair<int, Vec3>> node_gradients_;
};

}  // namespace filosim

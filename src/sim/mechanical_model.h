#pragma once
// The mechanical components of a scene: one TetBody per cell (driven by its core), one
// BeamChain per filopodium, by the component ids of geometry/component_index.h (ids beyond the
// filopodia are static parts, which have no DoFs).
#include <memory>
#include <span>
#include <vector>

#include "geometry/cell_geometry.h"
#include "mechanics/beam_chain.h"
#include "mechanics/tet_body.h"
#include "scene/scene.h"

namespace filosim {

/// A scene's settings for filopodium f: time step, mass floor, damping target (none for a
/// pinned root), medium.
BeamChainSettings beam_chain_settings(const Scene& scene, const FilopodiumGeometry& f);

class MechanicalModel {
 public:
  MechanicalModel(const Scene& scene, const Geometry& geometry);

  int body_count() const { return static_cast<int>(bodies_.size()); }
  int chain_count() const { return static_cast<int>(chains_.size()); }
  TetBody& body(int cell_index) { return *bodies_[static_cast<std::size_t>(cell_index)]; }
  const TetBody& body(int cell_index) const {
    return *bodies_[static_cast<std::size_t>(cell_index)];
  }
  BeamChain& chain(int f) { return *chains_[static_cast<std::size_t>(f)]; }
  const BeamChain& chain(int f) const { return *chains_[static_cast<std::size_t>(f)]; }

  /// Bodies then chains, indexed by component id.
  std::span<Component* const> components() const { return components_; }

  /// The first of node `node`'s velocity DoFs in component `id`: 3 per free body node (−1 for
  /// a driven core node), 6 per chain node, the translational ones first; −1 for static parts.
  Eigen::Index dof_of(int id, int node) const;
  /// The node positions of a body or chain [µm].
  const Mat3X& positions(int id) const;

 private:
  std::vector<std::unique_ptr<TetBody>> bodies_;
  std::vector<std::unique_ptr<BeamChain>> chains_;
  std::vector<Component*> components_;
};

}  // namespace filosim

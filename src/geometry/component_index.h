#pragma once
// The scene's numbering of its components: one convention for the proximity layer
// (collision/scene_proximity.h), the mechanical model and the stepper (sim/), and the rigid
// engine. The body of cell index i is component i; filopodium j (Geometry::filopodia[j]) is
// cells + j; the ids beyond are static parts without degrees of freedom: the scene's obstacles in
// file order, then the walls. Names are those of logs, errors and contacts.csv ("cell2",
// "cell1.fil14", "obstacle3", "walls").
#include <string>
#include <vector>

#include "geometry/cell_geometry.h"
#include "scene/scene.h"

namespace filosim {

class ComponentIndex {
 public:
  ComponentIndex(const Scene& scene, const Geometry& geometry);

  int cells() const { return static_cast<int>(cell_labels_.size()); }
  int filopodia() const { return static_cast<int>(filopodium_cells_.size()); }
  /// Bodies and filopodia: the components that move.
  int movable() const { return cells() + filopodia(); }

  int body(int cell_index) const { return cell_index; }
  int filopodium(int filopodium_index) const { return cells() + filopodium_index; }
  int obstacle(int obstacle_index) const { return movable() + obstacle_index; }

  bool is_body(int id) const { return id >= 0 && id < cells(); }
  bool is_filopodium(int id) const { return id >= cells() && id < movable(); }
  bool is_static(int id) const { return id >= movable(); }
  /// Of a filopodium's id: its index in Geometry::filopodia.
  int filopodium_index(int id) const { return id - cells(); }
  /// The index of the cell a body or filopodium belongs to; -1 for static parts.
  int cell_of(int id) const;

  std::string name(int id) const;

 private:
  std::vector<int> cell_labels_;
  std::vector<int> filopodium_cells_;   ///< cell index per filopodium
  std::vector<int> filopodium_labels_;  ///< label per filopodium
  int obstacles_ = 0;
};

}  // namespace filosim

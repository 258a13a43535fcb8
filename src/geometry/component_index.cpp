#include "geometry/component_index.h"

namespace filosim {

ComponentIndex::ComponentIndex(const Scene& scene, const Geometry& geometry)
    : obstacles_(static_cast<int>(scene.obstacles.size())) {
  for (const CellGeometry& c : geometry.cells) cell_labels_.push_back(c.label);
  for (const FilopodiumGeometry& f : geometry.filopodia) {
    filopodium_cells_.push_back(f.cell - 1);  // labels are 1-based cell indices
    filopodium_labels_.push_back(f.label);
  }
}

int ComponentIndex::cell_of(int id) const {
  if (is_body(id)) return id;
  if (is_filopodium(id)) return filopodium_cells_[static_cast<std::size_t>(filopodium_index(id))];
  return -1;
}

std::string ComponentIndex::name(int id) const {
  if (is_body(id)) return "cell" + std::to_string(cell_labels_[static_cast<std::size_t>(id)]);
  if (is_filopodium(id)) {
    const auto f = static_cast<std::size_t>(filopodium_index(id));
    return "cell" + std::to_string(cell_labels_[static_cast<std::size_t>(filopodium_cells_[f])]) +
           ".fil" + std::to_string(filopodium_labels_[f]);
  }
  const int obstacle = id - movable();
  if (obstacle >= 0 && obstacle < obstacles_) return "obstacle" + std::to_string(obstacle + 1);
  return "walls";
}

}  // namespace filosim

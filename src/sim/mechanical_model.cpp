#include "sim/mechanical_model.h"

#include "common/error.h"
#include "common/units.h"
#include "mechanics/tet_core.h"

namespace filosim {

MechanicalModel::MechanicalModel(const Scene& scene, const Geometry& geometry) {
  const double h = scene.info.time_step_s;
  for (std::size_t c = 0; c < geometry.cells.size(); ++c) {
    const CellGeometry& cell = geometry.cells[c];
    const CellSpec& spec = scene.cells[c];
    TetBodySettings settings;
    settings.time_step_s = h;
    settings.min_mass_ratio = scene.solver.min_mass_ratio;
    settings.min_damping_ratio = scene.solver.min_damping_ratio;
    settings.compliance = scene.solver.compliance;
    settings.free_motion_tolerance = scene.solver.free_motion_tolerance;
    settings.core_nodes = select_core_nodes(cell.mesh, spec.trajectory.core_radius_um);
    if (static_cast<Eigen::Index>(settings.core_nodes.size()) == cell.mesh.node_count()) {
      throw InputError(spec.where,
                       "the driven core (trajectory.core_radius = " +
                           format_quantity(spec.trajectory.core_radius_um, Dimension::length) +
                           ") takes in every node of the body: nothing is left to "
                           "deform; give a smaller core_radius");
    }
    bodies_.push_back(
        std::make_unique<TetBody>(cell.mesh, scene.material(spec.material), settings));
  }
  for (const FilopodiumGeometry& f : geometry.filopodia) {
    chains_.push_back(
        std::make_unique<BeamChain>(f, scene.material(f.material), beam_chain_settings(scene, f)));
  }
  for (auto& b : bodies_) components_.push_back(b.get());
  for (auto& c : chains_) components_.push_back(c.get());
}

BeamChainSettings beam_chain_settings(const Scene& scene, const FilopodiumGeometry& f) {
  // A pinned root leaves the chain a hinge that nothing elastic holds: lightened, a filopodium
  // under a strong tip force would swing about it by radians in one step (docs/scene-format.md).
  const double damping_ratio =
      f.root == RootKind::pinned ? 0.0 : scene.solver.filopodium_min_damping_ratio;
  return {scene.info.time_step_s, scene.solver.min_mass_ratio, damping_ratio,
          scene.medium.viscosity_pa_s};
}

Eigen::Index MechanicalModel::dof_of(int id, int node) const {
  if (id < body_count()) return bodies_[static_cast<std::size_t>(id)]->dof_index(node);
  if (id < static_cast<int>(components_.size())) return 6 * Eigen::Index{node};
  return -1;
}

const Mat3X& MechanicalModel::positions(int id) const {
  return id < body_count() ? body(id).positions() : chain(id - body_count()).positions();
}

}  // namespace filosim

#include "pipeline/internal/mesh_sink.h"

#include "common/state_archive.h"
#include "pipeline/internal/run_state.h"

namespace filosim::pipeline_internal {

MeshSink::MeshSink(const RunContext& c) : context_(c) {}

void MeshSink::consume(const Frame& frame, const std::vector<std::vector<Eigen::Index>>& driven,
                       const std::vector<VecX>& von_mises_pa) {
  ScopedStage stage(context_.clock, "output.meshes");
  const Geometry& g = context_.geometry;
  Eigen::Index nodes = 0, tets = 0;
  for (const auto& c : g.cells) {
    nodes += c.mesh.node_count();
    tets += c.mesh.tet_count();
  }
  Mat3X points(3, nodes);
  Mat4Xi cells(4, tets);
  VtkArray label{"cell_label", MatX(1, nodes), true},
      displacement{"displacement_um", MatX(3, nodes)},
      is_driven{"driven", MatX::Zero(1, nodes), true}, stress{"von_mises_Pa", MatX::Zero(1, tets)};
  Eigen::Index p = 0, t = 0;
  for (std::size_t c = 0; c < g.cells.size(); ++c) {
    const TetMesh& m = g.cells[c].mesh;
    const Mat3X& x = frame.body_positions[c];
    points.middleCols(p, m.node_count()) = x;
    displacement.values.middleCols(p, m.node_count()) = x - m.rest_positions;
    label.values.middleCols(p, m.node_count()).setConstant(g.cells[c].label);
    cells.middleCols(t, m.tet_count()) = m.tets.array() + static_cast<int>(p);
    if (c < driven.size()) {
      for (Eigen::Index n : driven[c]) is_driven.values(0, p + n) = 1;
    }
    if (c < von_mises_pa.size())
      stress.values.middleCols(t, m.tet_count()) = von_mises_pa[c].transpose();
    p += m.node_count();
    t += m.tet_count();
  }
  const std::string n = context_.frame_number(frame.index);
  const auto folder = context_.out / "meshes";
  write_vtu_tetrahedra(folder / ("cells_" + n + ".vtu"), points, cells,
                       {label, displacement, is_driven}, {stress});
  // The collection's time is the acquisition time, so ParaView plays the sequence as imaged.
  const double time = frame.index * context_.scene.info.frame_interval_s;
  datasets_.push_back({time, "cells_" + n + ".vtu", 0});

  if (g.filopodia.empty()) return;
  Eigen::Index count = 0;
  for (const auto& x : frame.filopodium_positions) count += x.cols();
  Mat3X line_points(3, count);
  VtkArray radius{"radius_um", MatX(1, count)}, fil_label{"filopodium_label", MatX(1, count), true};
  std::vector<Eigen::Index> sizes;
  Eigen::Index q = 0;
  for (std::size_t f = 0; f < g.filopodia.size(); ++f) {
    const Mat3X& x = frame.filopodium_positions[f];
    line_points.middleCols(q, x.cols()) = x;
    radius.values.middleCols(q, x.cols()).setConstant(g.filopodia[f].radius_um);
    fil_label.values.middleCols(q, x.cols()).setConstant(g.filopodia[f].label);
    sizes.push_back(x.cols());
    q += x.cols();
  }
  write_vtp_polylines(folder / ("filopodia_" + n + ".vtp"), line_points, sizes,
                      {radius, fil_label});
  datasets_.push_back({time, "filopodia_" + n + ".vtp", 1});
}

void MeshSink::finish() {
  ScopedStage stage(context_.clock, "output.meshes", false);
  write_pvd(context_.out / "meshes" / "cells.pvd", datasets_);
}

void MeshSink::save_run_state(StateWriter& out) const { out(datasets_); }
void MeshSink::restore_run_state(StateReader& in) { in(datasets_); }

}  // namespace filosim::pipeline_internal

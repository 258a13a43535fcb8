#pragma once
// VTK meshes of every frame (stage output.meshes; docs/outputs.md, "Meshes"): one .vtu of all cell
// bodies and one .vtp of all filopodia per frame, indexed by cells.pvd.
#include <vector>

#include "geometry/frame.h"
#include "io/vtk_xml.h"
#include "pipeline/internal/run_context.h"

namespace filosim {
class StateReader;
class StateWriter;
}  // namespace filosim

namespace filosim::pipeline_internal {

class MeshSink {
 public:
  explicit MeshSink(const RunContext& context);

  /// `driven`: per cell, its driven core nodes; `von_mises_pa`: per cell, the stress per
  /// tetrahedron (both empty without mechanics: no node is driven, no stress).
  void consume(const Frame& frame, const std::vector<std::vector<Eigen::Index>>& driven,
               const std::vector<VecX>& von_mises_pa);
  void finish();

  /// The .pvd entries of the frames so far, for a checkpoint (docs/outputs.md, "Checkpoints
  /// and --resume").
  void save_run_state(StateWriter& out) const;
  void restore_run_state(StateReader& in);

 private:
  const RunContext& context_;
  std::vector<PvdDataSet> datasets_;
};

}  // namespace filosim::pipeline_internal

#include "pipeline/internal/engine_recorder.h"

#include <algorithm>

#include "collision/scene_proximity.h"
#include "mechanics/tet_core.h"

namespace filosim::pipeline_internal {
namespace {

// |A ∩ B| / |A ∪ B| of the cells' voxels, label by label (a voxel counts where both give it to
// the same cell); 1 when both are empty.
double jaccard(const VolumeU16& a, const VolumeU16& b) {
  long both = 0, either = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == 0 && b[i] == 0) continue;
    ++either;
    if (a[i] == b[i]) ++both;
  }
  return either == 0 ? 1.0 : static_cast<double>(both) / static_cast<double>(either);
}

}  // namespace

EngineRecorder::EngineRecorder(const Scene& scene, const EngineRecorder* reference)
    : scene_(scene), reference_(reference), last_(std::chrono::steady_clock::now()) {}

EngineRecorder::~EngineRecorder() = default;

void EngineRecorder::start(const Geometry& geometry) {
  geometry_ = &geometry;
  proximity_ = make_scene_proximity(scene_, geometry);
  for (std::size_t c = 0; c < geometry.cells.size(); ++c) {
    const TetMesh& mesh = geometry.cells[c].mesh;
    cores_.push_back(select_core_nodes(mesh, scene_.cells[c].trajectory.core_radius_um));
    Vec3 mean = Vec3::Zero();
    for (Eigen::Index n : cores_.back()) mean += mesh.rest_positions.col(n);
    rest_core_means_.push_back(mean / static_cast<double>(cores_.back().size()));
  }
}

void EngineRecorder::step(const StepRecord& r) {
  pending_.mechanics_ms += r.ms_dynamics + r.ms_detection + r.ms_response;
  pending_.contacts_mean += r.contact_rows;
  pending_.force_mean_pn += r.total_normal_force_pn;
  ++pending_steps_;
}

void EngineRecorder::frame(const Frame& f, const VolumeU16* cell_mask) {
  FrameFigures out = pending_;
  if (pending_steps_ > 0) {
    out.contacts_mean /= pending_steps_;
    out.force_mean_pn /= pending_steps_;
  }
  pending_ = FrameFigures{};
  pending_steps_ = 0;
  out.frame = f.index;
  const Geometry& g = *geometry_;
  if (proximity_) {
    set_frame_positions(*proximity_, ComponentIndex(scene_, g), f);
    for (const Contact& c : proximity_->detect()) {
      out.penetration_um = std::max(out.penetration_um, -c.gap_um);
    }
  }
  std::vector<Vec3> carried(g.cells.size());  // each core's own shift since frame 0
  for (std::size_t c = 0; c < g.cells.size(); ++c) {
    Vec3 mean = Vec3::Zero();
    for (Eigen::Index n : cores_[c]) mean += f.body_positions[c].col(n);
    carried[c] = mean / static_cast<double>(cores_[c].size()) - rest_core_means_[c];
    const Vec3 planned = f.core_centers_um[c] - g.cells[c].rest_centroid_um;
    out.core_lag_um = std::max(out.core_lag_um, (carried[c] - planned).norm());
  }
  for (std::size_t k = 0; k < g.filopodia.size(); ++k) {
    const FilopodiumGeometry& fil = g.filopodia[k];
    const Vec3 rest_tip = fil.rest_positions.rightCols<1>();
    const Vec3 tip = f.filopodium_positions[k].rightCols<1>();
    const double d = (tip - rest_tip - carried[static_cast<std::size_t>(fil.cell - 1)]).norm();
    out.tip_mean_um += d / static_cast<double>(g.filopodia.size());
    out.tip_max_um = std::max(out.tip_max_um, d);
  }
  if (cell_mask) {
    if (reference_) {
      if (const VolumeU16* other = reference_->mask(f.index))
        out.jaccard = jaccard(*other, *cell_mask);
    } else {
      masks_.emplace(f.index, *cell_mask);
    }
    last_mask_ = *cell_mask;
  }
  const auto now = std::chrono::steady_clock::now();
  out.wall_s = std::chrono::duration<double>(now - last_).count();
  last_ = now;
  frames_.push_back(out);
}

const VolumeU16* EngineRecorder::mask(int frame) const {
  const auto it = masks_.find(frame);
  return it == masks_.end() ? nullptr : &it->second;
}

}  // namespace filosim::pipeline_internal

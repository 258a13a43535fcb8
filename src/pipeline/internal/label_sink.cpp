#include "pipeline/internal/label_sink.h"

#include "common/state_archive.h"
#include "io/atomic_file.h"
#include "io/tiff.h"
#include "pipeline/internal/run_state.h"
#include "pipeline/stage_plan.h"

namespace filosim::pipeline_internal {
namespace {

// The body's current centroid: the rest volumes' weights carried by the tets' current
// positions (volume-weighted mean of tet centroids).
Vec3 centroid(const CellGeometry& cell, const Mat3X& x) {
  Vec3 sum = Vec3::Zero();
  double volume = 0.0;
  for (Eigen::Index t = 0; t < cell.mesh.tets.cols(); ++t) {
    const Vec3 a = x.col(cell.mesh.tets(0, t));
    Mat3 d;
    Vec3 c = a;
    for (int k = 1; k < 4; ++k) {
      d.col(k - 1) = x.col(cell.mesh.tets(k, t)) - a;
      c += x.col(cell.mesh.tets(k, t));
    }
    const double v = d.determinant() / 6.0;
    sum += v * c / 4.0;
    volume += v;
  }
  return sum / volume;
}

nlohmann::json point(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

LabelSink::LabelSink(const RunContext& c) : context_(c), masks_on_(scene_writes_masks(c.scene)) {
  if (masks_on_) {
    grid_ = c.output_grid();
    tracks_.emplace(static_cast<int>(c.geometry.cells.size()));
  }
  filopodia_ = nlohmann::json::array();
  for (const FilopodiumGeometry& f : c.geometry.filopodia) {
    filopodia_.push_back({{"label", f.label},
                          {"cell", f.cell},
                          {"radius_um", f.radius_um},
                          {"root", f.root == RootKind::pinned ? "pinned" : "clamped"},
                          {"frames", nlohmann::json::array()}});
  }
  tracks_csv_ << "frame,cell,core_x_um,core_y_um,core_z_um,centroid_x_um,centroid_y_um,"
                 "centroid_z_um\n";
  tracks_csv_.precision(17);
}

void LabelSink::consume(const Frame& frame) {
  ScopedStage stage(context_.clock, "output.labels");
  if (masks_on_) write_masks(frame);
  record_filopodia(frame);
  record_tracks(frame);
}

void LabelSink::write_masks(const Frame& frame) {
  masks_ = rasterize_labels(context_.geometry, frame, grid_);
  tie_voxels_ += masks_->tie_voxels;
  const std::size_t cells = context_.geometry.cells.size();
  std::vector<bool> present(cells, false);
  for (std::uint16_t l : masks_->cells.values()) {
    if (l != 0) present[static_cast<std::size_t>(l - 1)] = true;
  }
  const std::vector<int> labels = tracks_->observe(frame.index, present);
  // Track labels differ from cell labels only after a cell left the volume and came back.
  VolumeU16 tracked = masks_->cells;
  for (std::uint16_t& l : tracked.values()) {
    if (l != 0) l = static_cast<std::uint16_t>(labels[static_cast<std::size_t>(l - 1)]);
  }
  const TiffStackInfo info{grid_.size, grid_.voxel_size_um, context_.scene.info.frame_interval_s};
  const auto gt = context_.ground_truth_folder();
  const std::string n = context_.frame_number(frame.index);
  write_tiff_stack(gt / "SEG" / ("man_seg" + n + ".tif"), tracked.values(), info);
  write_tiff_stack(gt / "TRA" / ("man_track" + n + ".tif"), tracked.values(), info);
  if (!context_.geometry.filopodia.empty()) {
    write_tiff_stack(gt / "FIL" / ("fil" + n + ".tif"), masks_->filopodia.values(), info);
  }
  const int last = context_.scene.info.frames - 1;
  if (frame.index == 0 || frame.index == last / 2 || frame.index == last) {
    kept_[frame.index] = LabelMasks{tracked, masks_->filopodia, masks_->tie_voxels};
  }
}

void LabelSink::record_filopodia(const Frame& frame) {
  for (std::size_t f = 0; f < context_.geometry.filopodia.size(); ++f) {
    const Mat3X& x = frame.filopodium_positions[f];
    nlohmann::json centreline = nlohmann::json::array();
    double length = 0.0;
    for (Eigen::Index i = 0; i < x.cols(); ++i) {
      centreline.push_back(point(x.col(i)));
      if (i > 0) length += (x.col(i) - x.col(i - 1)).norm();
    }
    filopodia_[f]["frames"].push_back({{"frame", frame.index},
                                       {"centerline_um", centreline},
                                       {"base_um", point(x.col(0))},
                                       {"tip_um", point(x.col(x.cols() - 1))},
                                       {"length_um", length},
                                       {"tip_force_pN", point(frame.tip_forces_pn[f])}});
  }
}

void LabelSink::record_tracks(const Frame& frame) {
  for (std::size_t c = 0; c < context_.geometry.cells.size(); ++c) {
    const Vec3& core = frame.core_centers_um[c];
    const Vec3 g = centroid(context_.geometry.cells[c], frame.body_positions[c]);
    tracks_csv_ << frame.index << ',' << context_.geometry.cells[c].label << ',' << core.x() << ','
                << core.y() << ',' << core.z() << ',' << g.x() << ',' << g.y() << ',' << g.z()
                << '\n';
  }
}

void LabelSink::finish() {
  ScopedStage stage(context_.clock, "output.labels", false);
  const auto gt = context_.ground_truth_folder();
  if (tracks_) {
    write_file_atomically(gt / "TRA" / "man_track.txt",
                          [&](std::ostream& o) { o << tracks_->man_track_text(); });
  }
  if (!context_.geometry.filopodia.empty()) {
    write_file_atomically(gt / "FIL" / "filopodia.json", [&](std::ostream& o) {
      o << nlohmann::json{{"filopodia", filopodia_}}.dump(1) << '\n';
    });
  }
  write_file_atomically(context_.out / "tracks.csv",
                        [&](std::ostream& o) { o << tracks_csv_.str(); });
}

// The kept masks are read back from the files written (man_seg holds the track-labelled cell
// mask kept); the centrelines as CBOR, which keeps every double's bits; tracks.csv's text.
template <class Archive>
void LabelSink::persist_run_state(Archive& archive) {
  if (tracks_) archive(*tracks_);
  archive(tie_voxels_);
  std::vector<int> kept;
  for (const auto& [frame, masks] : kept_) kept.push_back(frame);
  archive(kept);
  const auto gt = context_.ground_truth_folder();
  for (int frame : kept) {
    LabelMasks& masks = kept_[frame];
    const std::string n = context_.frame_number(frame);
    persist_written_volume(archive, masks.cells, gt / "SEG" / ("man_seg" + n + ".tif"));
    // Without filopodia the mask is not written: it holds no label.
    if (context_.geometry.filopodia.empty()) {
      persist_grid(archive, masks.filopodia);
    } else {
      persist_written_volume(archive, masks.filopodia, gt / "FIL" / ("fil" + n + ".tif"));
    }
    archive(masks.tie_voxels);
  }
  std::vector<std::uint8_t> filopodia;
  std::string tracks;
  if constexpr (!Archive::reads) {
    filopodia = nlohmann::json::to_cbor(filopodia_);
    tracks = tracks_csv_.str();
  }
  archive(filopodia)(tracks);
  if constexpr (Archive::reads) {
    filopodia_ = nlohmann::json::from_cbor(filopodia);
    tracks_csv_.str(tracks);
    tracks_csv_.seekp(0, std::ios::end);  // str() leaves the put position at the start
  }
}

void LabelSink::save_run_state(StateWriter& out) const {
  const_cast<LabelSink&>(*this).persist_run_state(out);  // the writer only reads
}
void LabelSink::restore_run_state(StateReader& in) { persist_run_state(in); }

}  // namespace filosim::pipeline_internal

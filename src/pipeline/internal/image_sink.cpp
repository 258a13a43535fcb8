#include "pipeline/internal/image_sink.h"

#include <algorithm>

#include "common/state_archive.h"
#include "common/stopwatch.h"
#include "io/tiff.h"
#include "pipeline/internal/run_state.h"
#include "render/camera.h"
#include "render/label_raster.h"
#include "render/phantom_grid.h"
#include "render/snr.h"

namespace filosim::pipeline_internal {
namespace {

Volume read_measured_psf(const PsfSpec& psf) {
  const TiffStack stack = read_tiff_stack(psf.file);
  Volume v(stack.dims, psf.voxel_size_um);
  std::copy(stack.values.begin(), stack.values.end(), v.data());
  return v;
}

}  // namespace

ImageSink::ImageSink(const RunContext& c) : context_(c) {
  const Scene& s = c.scene;
  {
    Stopwatch clock;
    texture_ = std::make_unique<Texture>(c.geometry, s.texture, s.info.seed);
    c.clock.add_overhead("texture", clock.seconds());  // seeding: once, not a frame
  }
  renderer_ =
      std::make_unique<PhantomRenderer>(*texture_, phantom_grid_geometry(s.info, s.microscope));
  if (s.output.images) {
    if (s.effects.optics.blur && s.microscope.psf.model == PsfModel::file) {
      measured_psf_ = read_measured_psf(s.microscope.psf);
    }
    microscope_ = std::make_unique<Microscope>(s, measured_psf_ ? &*measured_psf_ : nullptr);
  }
}

void ImageSink::consume(const Frame& frame, const VolumeU16* cell_mask) {
  const Scene& s = context_.scene;
  const Volume& phantom = renderer_->render(frame);
  const PhantomFrameTiming& t = renderer_->last_timing();
  context_.clock.add("texture", t.positions_s);
  context_.clock.add("phantom", t.splatting_s);
  particles_outside_max_ = std::max<long>(particles_outside_max_, t.particles_outside);
  const VoxelGridGeometry& grid = renderer_->grid();
  const TiffStackInfo phantom_info{grid.size, grid.voxel_size_um, s.info.frame_interval_s};
  if (s.output.phantom) {
    ScopedStage stage(context_.clock, "output.phantom");
    write_tiff_stack(context_.out / "phantom" / ("p" + context_.frame_number(frame.index) + ".tif"),
                     phantom.values(), phantom_info);
  }
  if (!microscope_) return;
  microscope_->image(phantom, static_cast<std::uint64_t>(frame.index), grey_);
  if (frame.index == 0) {
    // The CTC's SNR needs the cell masks: made here when the labels are not written.
    if (cell_mask != nullptr) {
      snr_frame0_ = ctc_snr(grey_, *cell_mask);
    } else {
      snr_frame0_ =
          ctc_snr(grey_, rasterize_labels(context_.geometry, frame, context_.output_grid()).cells);
    }
  }
  {
    ScopedStage stage(context_.clock, "output.images");
    const TiffStackInfo info{grey_.dims(), s.microscope.voxel_size_um, s.info.frame_interval_s};
    const auto path =
        context_.sequence_folder() / ("t" + context_.frame_number(frame.index) + ".tif");
    if (s.microscope.camera.bit_depth == 8) {
      write_tiff_stack(path, narrow_to_u8(grey_).values(), info);
    } else {
      write_tiff_stack(path, grey_.values(), info);
    }
  }
  const int last = s.info.frames - 1;
  if (frame.index == 0 || frame.index == last / 2 || frame.index == last)
    kept_[frame.index] = grey_;
}

void ImageSink::report_stages() const {
  if (!microscope_) return;
  for (const auto& [name, timing] : microscope_->stage_timings()) {
    const auto before = optics_before_.find(name);
    const StageTiming earlier = before != optics_before_.end() ? before->second : StageTiming{};
    context_.clock.set(name, earlier.calls + timing.calls, earlier.seconds + timing.seconds);
  }
}

template <class Archive>
void ImageSink::persist_run_state(Archive& archive) {
  std::vector<int> kept;
  for (const auto& [frame, grey] : kept_) kept.push_back(frame);
  archive(kept);
  for (int frame : kept) {
    persist_written_volume(
        archive, kept_[frame],
        context_.sequence_folder() / ("t" + context_.frame_number(frame) + ".tif"));
  }
  archive(snr_frame0_)(particles_outside_max_);
  std::map<std::string, StageTiming> optics = optics_before_;
  if constexpr (!Archive::reads) {
    if (microscope_) {
      for (const auto& [name, timing] : microscope_->stage_timings()) {
        optics[name].calls += timing.calls;
        optics[name].seconds += timing.seconds;
      }
    }
  }
  archive(optics);
  if constexpr (Archive::reads) optics_before_ = optics;
}

void ImageSink::save_run_state(StateWriter& out) const {
  const_cast<ImageSink&>(*this).persist_run_state(out);  // the writer only reads
}
void ImageSink::restore_run_state(StateReader& in) { persist_run_state(in); }

nlohmann::json ImageSink::texture_report() const {
  nlohmann::json particles = nlohmann::json::array();
  for (const auto& c : texture_->counts()) {
    particles.push_back({{"cell", c.label},
                         {"body", c.body},
                         {"filopodia", c.filopodia},
                         {"total", c.body + c.filopodia}});
  }
  return {{"particles", particles},
          {"seeding_seconds", texture_->seeding_seconds()},
          {"particles_outside_max", particles_outside_max_}};
}

nlohmann::json ImageSink::images_report() const {
  nlohmann::json out;
  const VoxelGridGeometry& g = renderer_->grid();
  out["phantom_size"] = {g.size.x(), g.size.y(), g.size.z()};
  if (microscope_) {
    const Vec3i& size = context_.scene.microscope.size;
    out["frame_size"] = {size.x(), size.y(), size.z()};
    out["snr_frame0"] = snr_frame0_ ? nlohmann::json(*snr_frame0_) : nlohmann::json(nullptr);
  }
  return out;
}

}  // namespace filosim::pipeline_internal

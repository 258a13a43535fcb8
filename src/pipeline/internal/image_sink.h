#pragma once
// Fluorescence: the particle texture, the phantom of each frame and, through the virtual
// microscope, the images (stages texture, phantom, optics.*, output.images, output.phantom).
// Built only when images or the phantom are written.
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "geometry/frame.h"
#include "pipeline/internal/run_context.h"
#include "render/microscope.h"
#include "render/phantom_renderer.h"
#include "render/texture.h"
#include "render/volume.h"

namespace filosim {
class StateReader;
class StateWriter;
}  // namespace filosim

namespace filosim::pipeline_internal {

class ImageSink {
 public:
  explicit ImageSink(const RunContext& context);

  /// Renders and writes frame `frame.index`; `cell_mask` (the frame's cell labels, may be null)
  /// gives frame 0's signal-to-noise ratio.
  void consume(const Frame& frame, const VolumeU16* cell_mask);

  /// The grey levels of the frames kept for previews (first, middle, last).
  const std::map<int, VolumeU16>& kept_frames() const { return kept_; }
  bool writes_images() const { return microscope_ != nullptr; }

  nlohmann::json texture_report() const;
  nlohmann::json images_report() const;
  /// Adds the optics stages' times to the clock (at the end of the run).
  void report_stages() const;

  /// What the sink keeps over the run, for a checkpoint: the kept frames (read back from the
  /// frames written), frame 0's SNR, the optics stages' figures (docs/outputs.md, "Checkpoints and
  /// --resume"). The texture is seeded again from the scene's seed and the camera's noise is keyed
  /// by the frame, so both come back bit for bit without being saved.
  void save_run_state(StateWriter& out) const;
  void restore_run_state(StateReader& in);

 private:
  template <class Archive>
  void persist_run_state(Archive& archive);

  const RunContext& context_;
  std::unique_ptr<Texture> texture_;
  std::unique_ptr<PhantomRenderer> renderer_;
  std::unique_ptr<Microscope> microscope_;
  std::optional<Volume> measured_psf_;
  VolumeU16 grey_;
  std::map<int, VolumeU16> kept_;
  std::optional<double> snr_frame0_;
  long particles_outside_max_ = 0;
  // A resumed run's optics stages before the resume: its microscope counts from there on.
  std::map<std::string, StageTiming> optics_before_;
};

}  // namespace filosim::pipeline_internal

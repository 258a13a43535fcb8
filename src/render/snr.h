#pragma once
// Signal-to-noise ratio of a frame as the Cell Tracking Challenge defines it (Maška et al.;
// docs/outputs.md run.json snr_frame0): |mean(foreground) − mean(background)| / std(background),
// foreground = voxels whose mask label is > 0, std the population standard deviation.
#include <optional>

#include "render/volume.h"

namespace filosim {

/// The SNR of `image` under `mask` (same dims); nullopt when the foreground or the background
/// is empty or the background has no spread (the ratio is then undefined or infinite).
std::optional<double> ctc_snr(const VolumeU16& image, const VolumeU16& mask);
std::optional<double> ctc_snr(const Volume& image, const VolumeU16& mask);

}  // namespace filosim

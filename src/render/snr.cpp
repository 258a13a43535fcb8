#include "render/snr.h"

#include <cmath>
#include <stdexcept>

namespace filosim {
namespace {

template <class T>
std::optional<double> snr_of(const BasicVolume<T>& image, const VolumeU16& mask) {
  if (image.dims() != mask.dims()) throw std::invalid_argument("ctc_snr: image and mask differ");
  // Two passes (means, then the spread about the mean) in index order: exact enough and the
  // same on every run.
  double fg_sum = 0.0, bg_sum = 0.0;
  std::size_t fg = 0, bg = 0;
  for (std::size_t n = 0; n < image.size(); ++n) {
    if (mask[n] > 0) {
      fg_sum += image[n];
      ++fg;
    } else {
      bg_sum += image[n];
      ++bg;
    }
  }
  if (fg == 0 || bg == 0) return std::nullopt;
  const double fg_mean = fg_sum / static_cast<double>(fg);
  const double bg_mean = bg_sum / static_cast<double>(bg);
  double spread = 0.0;
  for (std::size_t n = 0; n < image.size(); ++n) {
    if (mask[n] > 0) continue;
    const double d = image[n] - bg_mean;
    spread += d * d;
  }
  const double bg_std = std::sqrt(spread / static_cast<double>(bg));
  if (!(bg_std > 0.0)) return std::nullopt;
  return std::abs(fg_mean - bg_mean) / bg_std;
}

}  // namespace

std::optional<double> ctc_snr(const VolumeU16& image, const VolumeU16& mask) {
  return snr_of(image, mask);
}
std::optional<double> ctc_snr(const Volume& image, const VolumeU16& mask) {
  return snr_of(image, mask);
}

}  // namespace filosim

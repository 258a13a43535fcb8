#pragma once
// Preview pictures of 3D stacks (docs/outputs.md, previews): projections and slices of images and
// label masks, contrast stretched or coloured, with anisotropic voxels resampled to square
// pixels and a scale bar. Volumes are x fastest, then y, then z.
#include <cstdint>
#include <span>
#include <vector>

#include "common/types.h"
#include "io/png.h"

namespace filosim {

/// A 2D float picture, rows top to bottom (y), `width` columns.
struct Plane {
  int width = 0;
  int height = 0;
  std::vector<float> values;
  double pixel_width_um = 1.0;
  double pixel_height_um = 1.0;
};

enum class View { xy, xz };

/// Maximum intensity projection along z (xy view) or along y (xz view; z runs down).
Plane max_projection(std::span<const float> volume, const Vec3i& dims, const Vec3& voxel_um,
                     View view);
/// The slice through index `index` of z (xy view) or y (xz view).
Plane slice(std::span<const float> volume, const Vec3i& dims, const Vec3& voxel_um, View view,
            int index);
/// Labels seen from the front: the first non-zero label along z (xy) or y (xz).
Plane label_projection(std::span<const float> labels, const Vec3i& dims, const Vec3& voxel_um,
                       View view);

/// Grey levels between `lo` (black) and `hi` (white).
RgbImage grey(const Plane& p, float lo, float hi);
/// The 0.5 % and 99.8 % quantiles of a set of planes (a common window for side-by-side views).
std::pair<float, float> display_window(const std::vector<const Plane*>& planes);
/// A distinct, stable colour per label; 0 is black.
RgbImage coloured_labels(const Plane& p);
/// Nearest-neighbour resampling to square pixels of size min(pixel width, pixel height).
RgbImage square_pixels(const RgbImage& image, double pixel_width_um, double pixel_height_um);
/// Pictures left to right (top aligned) with `gap` pixels of dark grey between them.
RgbImage side_by_side(const std::vector<RgbImage>& images, int gap);
/// Pictures top to bottom (left aligned).
RgbImage stacked(const std::vector<RgbImage>& images, int gap);
/// A white bar of `length_um` in the lower-left corner of a picture with square pixels.
void draw_scale_bar(RgbImage& image, double pixel_um, double length_um);

}  // namespace filosim

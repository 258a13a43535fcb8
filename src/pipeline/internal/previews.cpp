#include "pipeline/internal/previews.h"

#include "io/png.h"
#include "io/preview.h"

namespace filosim::pipeline_internal {
namespace {

constexpr double kScaleBarUm = 5.0;
constexpr int kGap = 6;

std::vector<float> as_float(const VolumeU16& v) {
  return std::vector<float>(v.values().begin(), v.values().end());
}

// A plane as a picture with square pixels and a scale bar.
RgbImage finish(RgbImage image, const Plane& p) {
  RgbImage square = square_pixels(image, p.pixel_width_um, p.pixel_height_um);
  draw_scale_bar(square, std::min(p.pixel_width_um, p.pixel_height_um), kScaleBarUm);
  return square;
}

// XY above XZ of one volume, as grey levels in a shared window, or as label colours.
RgbImage views(const std::vector<Plane>& planes, bool labels, std::pair<float, float> window) {
  std::vector<RgbImage> pictures;
  for (const Plane& p : planes) {
    pictures.push_back(
        finish(labels ? coloured_labels(p) : grey(p, window.first, window.second), p));
  }
  return stacked(pictures, kGap);
}

void write_set(const RunContext& c, const std::string& prefix,
               const std::map<int, std::vector<float>>& volumes, const Vec3i& dims,
               const Vec3& voxel, bool labels) {
  std::vector<Plane> all;
  std::vector<std::vector<Plane>> mips, slices;
  for (const auto& [frame, v] : volumes) {
    if (labels) {
      mips.push_back(
          {label_projection(v, dims, voxel, View::xy), label_projection(v, dims, voxel, View::xz)});
    } else {
      mips.push_back(
          {max_projection(v, dims, voxel, View::xy), max_projection(v, dims, voxel, View::xz)});
    }
    slices.push_back({slice(v, dims, voxel, View::xy, dims.z() / 2),
                      slice(v, dims, voxel, View::xz, dims.y() / 2)});
    for (const auto& p : mips.back()) all.push_back(p);
  }
  std::vector<const Plane*> window_planes;
  for (const auto& p : all) window_planes.push_back(&p);
  const auto window = display_window(window_planes);
  std::vector<RgbImage> columns;
  for (const auto& m : mips) columns.push_back(views(m, labels, window));
  write_png(c.out / "previews" / (prefix + "mip.png"), side_by_side(columns, kGap));
  std::size_t i = 0;
  for (const auto& [frame, v] : volumes) {
    std::vector<const Plane*> own{&slices[i][0], &slices[i][1]};
    write_png(c.out / "previews" / (prefix + "orthoslices_" + c.frame_number(frame) + ".png"),
              side_by_side({views({slices[i][0]}, labels, display_window(own)),
                            views({slices[i][1]}, labels, display_window(own))},
                           kGap));
    ++i;
  }
}

}  // namespace

void write_previews(const RunContext& c, const std::map<int, VolumeU16>& frames,
                    const std::map<int, LabelMasks>& labels) {
  ScopedStage stage(c.clock, "output.previews");
  if (!frames.empty()) {
    std::map<int, std::vector<float>> v;
    for (const auto& [f, grey] : frames) v[f] = as_float(grey);
    const VolumeU16& first = frames.begin()->second;
    write_set(c, "", v, first.dims(), first.voxel_size_um(), false);
  }
  if (!labels.empty()) {
    std::map<int, std::vector<float>> cells, filopodia;
    for (const auto& [f, m] : labels) {
      cells[f] = as_float(m.cells);
      filopodia[f] = as_float(m.filopodia);
    }
    const VolumeU16& first = labels.begin()->second.cells;
    write_set(c, "labels_", cells, first.dims(), first.voxel_size_um(), true);
    if (!c.geometry.filopodia.empty()) {
      write_set(c, "filopodia_", filopodia, first.dims(), first.voxel_size_um(), true);
    }
  }
}

}  // namespace filosim::pipeline_internal

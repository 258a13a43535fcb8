#include "io/preview.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace filosim {
namespace {

std::size_t at(const Vec3i& d, int i, int j, int k) {
  return (static_cast<std::size_t>(k) * d.y() + j) * d.x() + i;
}

Plane empty_plane(const Vec3i& dims, const Vec3& voxel_um, View view) {
  Plane p;
  p.width = dims.x();
  p.height = view == View::xy ? dims.y() : dims.z();
  p.pixel_width_um = voxel_um.x();
  p.pixel_height_um = view == View::xy ? voxel_um.y() : voxel_um.z();
  p.values.assign(static_cast<std::size_t>(p.width) * p.height, 0.0f);
  return p;
}

// Visits the column of voxels behind pixel (u, v) front to back: along z for xy, along y for xz.
template <class F>
void for_each_pixel(const Vec3i& d, View view, F&& f) {
  const int depth = view == View::xy ? d.z() : d.y();
  const int rows = view == View::xy ? d.y() : d.z();
  for (int v = 0; v < rows; ++v) {
    for (int u = 0; u < d.x(); ++u) {
      f(u, v, depth, [&](int w) { return view == View::xy ? at(d, u, v, w) : at(d, u, w, v); });
    }
  }
}

}  // namespace

Plane max_projection(std::span<const float> volume, const Vec3i& dims, const Vec3& voxel_um,
                     View view) {
  assert(volume.size() == static_cast<std::size_t>(dims.prod()));
  Plane p = empty_plane(dims, voxel_um, view);
  for_each_pixel(dims, view, [&](int u, int v, int depth, auto index) {
    float m = -INFINITY;
    for (int w = 0; w < depth; ++w) m = std::max(m, volume[index(w)]);
    p.values[static_cast<std::size_t>(v) * p.width + u] = depth > 0 ? m : 0.0f;
  });
  return p;
}

Plane slice(std::span<const float> volume, const Vec3i& dims, const Vec3& voxel_um, View view,
            int index) {
  Plane p = empty_plane(dims, voxel_um, view);
  for_each_pixel(dims, view, [&](int u, int v, int, auto at_depth) {
    p.values[static_cast<std::size_t>(v) * p.width + u] = volume[at_depth(index)];
  });
  return p;
}

Plane label_projection(std::span<const float> labels, const Vec3i& dims, const Vec3& voxel_um,
                       View view) {
  Plane p = empty_plane(dims, voxel_um, view);
  for_each_pixel(dims, view, [&](int u, int v, int depth, auto index) {
    for (int w = 0; w < depth; ++w) {
      if (labels[index(w)] != 0.0f) {
        p.values[static_cast<std::size_t>(v) * p.width + u] = labels[index(w)];
        break;
      }
    }
  });
  return p;
}

std::pair<float, float> display_window(const std::vector<const Plane*>& planes) {
  std::vector<float> all;
  for (const Plane* p : planes) all.insert(all.end(), p->values.begin(), p->values.end());
  if (all.empty()) return {0.0f, 1.0f};
  const auto quantile = [&](double q) {
    const auto n = static_cast<std::size_t>(q * static_cast<double>(all.size() - 1));
    std::nth_element(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n), all.end());
    return all[n];
  };
  const float lo = quantile(0.005), hi = quantile(0.998);
  return {lo, hi > lo ? hi : lo + 1.0f};
}

RgbImage grey(const Plane& p, float lo, float hi) {
  RgbImage out(p.width, p.height);
  const float scale = hi > lo ? 255.0f / (hi - lo) : 0.0f;
  for (int y = 0; y < p.height; ++y) {
    for (int x = 0; x < p.width; ++x) {
      const float v = (p.values[static_cast<std::size_t>(y) * p.width + x] - lo) * scale;
      const auto g = static_cast<std::uint8_t>(std::clamp(v, 0.0f, 255.0f) + 0.5f);
      std::fill_n(out.at(x, y), 3, g);
    }
  }
  return out;
}

RgbImage coloured_labels(const Plane& p) {
  RgbImage out(p.width, p.height);
  for (int y = 0; y < p.height; ++y) {
    for (int x = 0; x < p.width; ++x) {
      const auto label = static_cast<unsigned>(p.values[static_cast<std::size_t>(y) * p.width + x]);
      if (label == 0) continue;
      // Golden-angle hues: neighbouring labels get clearly different colours.
      const double hue = std::fmod(label * 137.508, 360.0) / 60.0;
      const double c = 0.85, xval = c * (1.0 - std::abs(std::fmod(hue, 2.0) - 1.0)), m = 0.15;
      double r = 0, g = 0, b = 0;
      switch (static_cast<int>(hue)) {
        case 0:
          r = c;
          g = xval;
          break;
        case 1:
          r = xval;
          g = c;
          break;
        case 2:
          g = c;
          b = xval;
          break;
        case 3:
          g = xval;
          b = c;
          break;
        case 4:
          r = xval;
          b = c;
          break;
        default:
          r = c;
          b = xval;
          break;
      }
      std::uint8_t* px = out.at(x, y);
      px[0] = static_cast<std::uint8_t>(255 * (r + m));
      px[1] = static_cast<std::uint8_t>(255 * (g + m));
      px[2] = static_cast<std::uint8_t>(255 * (b + m));
    }
  }
  return out;
}

RgbImage square_pixels(const RgbImage& image, double pixel_width_um, double pixel_height_um) {
  const double pixel = std::min(pixel_width_um, pixel_height_um);
  const int w = std::max(1, static_cast<int>(std::lround(image.width * pixel_width_um / pixel)));
  const int h = std::max(1, static_cast<int>(std::lround(image.height * pixel_height_um / pixel)));
  RgbImage out(w, h);
  for (int y = 0; y < h; ++y) {
    const int sy = std::min(image.height - 1, static_cast<int>(y * pixel / pixel_height_um));
    for (int x = 0; x < w; ++x) {
      const int sx = std::min(image.width - 1, static_cast<int>(x * pixel / pixel_width_um));
      std::copy_n(image.at(sx, sy), 3, out.at(x, y));
    }
  }
  return out;
}

namespace {

// The images in a row (along x) or a column (along y), `gap` pixels of the background between.
RgbImage arranged(const std::vector<RgbImage>& images, int gap, bool along_x) {
  int length = 0, breadth = 0;
  for (const auto& i : images) {
    length += (along_x ? i.width : i.height) + (length > 0 ? gap : 0);
    breadth = std::max(breadth, along_x ? i.height : i.width);
  }
  RgbImage out(along_x ? length : breadth, along_x ? breadth : length, 40);
  int offset = 0;
  for (const auto& i : images) {
    for (int y = 0; y < i.height; ++y) {
      std::copy_n(i.at(0, y), 3 * i.width, along_x ? out.at(offset, y) : out.at(0, offset + y));
    }
    offset += (along_x ? i.width : i.height) + gap;
  }
  return out;
}

}  // namespace

RgbImage side_by_side(const std::vector<RgbImage>& images, int gap) {
  return arranged(images, gap, true);
}

RgbImage stacked(const std::vector<RgbImage>& images, int gap) {
  return arranged(images, gap, false);
}

void draw_scale_bar(RgbImage& image, double pixel_um, double length_um) {
  const int length = static_cast<int>(std::lround(length_um / pixel_um));
  const int thickness = std::max(2, image.height / 80);
  const int margin = std::max(4, image.height / 40);
  for (int y = image.height - margin - thickness; y < image.height - margin; ++y) {
    for (int x = margin; x < std::min(image.width, margin + length); ++x) {
      if (y >= 0) std::fill_n(image.at(x, y), 3, 255);
    }
  }
}

}  // namespace filosim

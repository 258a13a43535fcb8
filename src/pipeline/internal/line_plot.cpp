#include "pipeline/internal/line_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace filosim::pipeline_internal {
namespace {

// 3×5 glyphs, one row per 3-bit number, top row first (bit 2 = left column).
struct Glyph {
  char c;
  std::array<std::uint8_t, 5> rows;
};
constexpr Glyph kGlyphs[] = {
    {'0', {7, 5, 5, 5, 7}}, {'1', {2, 6, 2, 2, 7}}, {'2', {7, 1, 7, 4, 7}}, {'3', {7, 1, 7, 1, 7}},
    {'4', {5, 5, 7, 1, 1}}, {'5', {7, 4, 7, 1, 7}}, {'6', {7, 4, 7, 5, 7}}, {'7', {7, 1, 1, 1, 1}},
    {'8', {7, 5, 7, 5, 7}}, {'9', {7, 5, 7, 1, 7}}, {'.', {0, 0, 0, 0, 2}}, {'-', {0, 0, 7, 0, 0}},
    {'+', {0, 2, 7, 2, 0}}, {'e', {0, 7, 7, 4, 7}},
};

void put(RgbImage& image, int x, int y, const std::array<std::uint8_t, 3>& colour) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
  std::copy(colour.begin(), colour.end(), image.at(x, y));
}

// Bresenham, two pixels thick.
void line(RgbImage& image, int x0, int y0, int x1, int y1,
          const std::array<std::uint8_t, 3>& colour) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  for (;;) {
    put(image, x0, y0, colour);
    put(image, x0, y0 + 1, colour);
    if (x0 == x1 && y0 == y1) return;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

}  // namespace

void draw_text(RgbImage& image, int x, int y, const std::string& text,
               const std::array<std::uint8_t, 3>& colour, int scale) {
  for (char c : text) {
    for (const Glyph& g : kGlyphs) {
      if (g.c != c) continue;
      for (int row = 0; row < 5; ++row) {
        for (int col = 0; col < 3; ++col) {
          if (!(g.rows[static_cast<std::size_t>(row)] & (4 >> col))) continue;
          for (int i = 0; i < scale; ++i) {
            for (int j = 0; j < scale; ++j)
              put(image, x + col * scale + i, y + row * scale + j, colour);
          }
        }
      }
    }
    x += 4 * scale;
  }
}

RgbImage line_plot(const std::vector<PlotSeries>& series, int width, int height) {
  RgbImage image(width, height, 255);
  const int left = 70, right = width - 20, top = 20, bottom = height - 30;
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo;
  double y_lo = 0.0, y_hi = -std::numeric_limits<double>::infinity();
  for (const PlotSeries& s : series) {
    for (double v : s.x) x_lo = std::min(x_lo, v), x_hi = std::max(x_hi, v);
    for (double v : s.y) {
      if (!std::isfinite(v)) continue;
      y_lo = std::min(y_lo, v);
      y_hi = std::max(y_hi, v);
    }
  }
  if (!(x_hi > x_lo)) x_hi = x_lo + 1.0;
  if (!std::isfinite(x_lo)) x_lo = 0.0, x_hi = 1.0;
  if (!(y_hi > y_lo)) y_hi = y_lo + 1.0;
  const auto px = [&](double x) {
    return left + static_cast<int>(std::lround((x - x_lo) / (x_hi - x_lo) * (right - left)));
  };
  const auto py = [&](double y) {
    return bottom - static_cast<int>(std::lround((y - y_lo) / (y_hi - y_lo) * (bottom - top)));
  };
  const std::array<std::uint8_t, 3> grey{160, 160, 160}, black{0, 0, 0};
  line(image, left, top, left, bottom, grey);
  line(image, left, bottom, right, bottom, grey);
  for (const PlotSeries& s : series) {
    for (std::size_t i = 1; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i - 1]) || !std::isfinite(s.y[i])) continue;
      line(image, px(s.x[i - 1]), py(s.y[i - 1]), px(s.x[i]), py(s.y[i]), s.colour);
    }
  }
  draw_text(image, 4, top, number(y_hi), black);
  draw_text(image, 4, bottom - 10, number(y_lo), black);
  draw_text(image, left, bottom + 8, number(x_lo), black);
  draw_text(image, right - 40, bottom + 8, number(x_hi), black);
  return image;
}

}  // namespace filosim::pipeline_internal

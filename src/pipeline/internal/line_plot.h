#pragma once
// Small line plots as PNG pictures (filosim compare): a few series over a shared x axis, with
// the axis ranges written at the axes' ends in a 3×5 pixel digit font, so that a plot needs
// nothing but libpng. What the axes mean is said by the page that shows the plot
// (compare.md).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "io/png.h"

namespace filosim::pipeline_internal {

struct PlotSeries {
  std::vector<double> x, y;
  std::array<std::uint8_t, 3> colour;
};

/// A `width` × `height` picture: the series as polylines in a frame whose x range covers all
/// x and whose y range runs from min(0, min y) to the largest y (a flat series: to 1).
RgbImage line_plot(const std::vector<PlotSeries>& series, int width = 640, int height = 360);

/// The digits, '.', '-', 'e' and '+' of `text` at (x, y) (upper left), `scale` pixels per font
/// pixel; other characters are skipped as blanks.
void draw_text(RgbImage& image, int x, int y, const std::string& text,
               const std::array<std::uint8_t, 3>& colour, int scale = 2);

}  // namespace filosim::pipeline_internal

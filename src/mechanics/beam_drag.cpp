#include "mechanics/beam_drag.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace filosim {

SlenderRodDrag slender_rod_drag(double viscosity_pa_s, double length_um, double radius_um) {
  assert(viscosity_pa_s >= 0 && length_um > 0 && radius_um > 0);
  const double log_aspect = std::max(std::log(length_um / (2 * radius_um)), 1.0);
  const double pi = std::numbers::pi;
  return {2 * pi * viscosity_pa_s / (log_aspect - 0.2),
          4 * pi * viscosity_pa_s / (log_aspect + 0.84),
          4 * pi * viscosity_pa_s * radius_um * radius_um};
}

Mat6 beam_drag_block(const Mat3X& positions, Eigen::Index i, const SlenderRodDrag& drag) {
  const Eigen::Index n = positions.cols();
  assert(n >= 2 && i >= 0 && i < n);
  Mat6 b = Mat6::Zero();
  if (!drag.any()) return b;
  Vec3 direction = Vec3::Zero();
  double share = 0.0;
  for (const Eigen::Index e : {i - 1, i}) {  // the segments e → e + 1 that node i ends
    if (e < 0 || e + 1 >= n) continue;
    const Vec3 chord = positions.col(e + 1) - positions.col(e);
    const double length = chord.norm();
    if (length > 0) direction += chord / length;
    share += 0.5 * length;
  }
  const double norm = direction.norm();
  if (norm == 0) return b;  // a degenerate node: no direction to drag along
  const Vec3 t = direction / norm;
  const Mat3 axial = t * t.transpose();
  const Mat3 lateral = Mat3::Identity() - axial;
  b.topLeftCorner<3, 3>() = share * (drag.along * axial + drag.across * lateral);
  b.bottomRightCorner<3, 3>() =
      share * drag.spin * axial + drag.across * share * share * share / 12 * lateral;
  return b;
}

std::vector<Mat6> beam_drag_blocks(const Mat3X& positions, const SlenderRodDrag& drag) {
  std::vector<Mat6> blocks;
  for (Eigen::Index i = 0; i < positions.cols(); ++i)
    blocks.push_back(beam_drag_block(positions, i, drag));
  return blocks;
}

}  // namespace filosim

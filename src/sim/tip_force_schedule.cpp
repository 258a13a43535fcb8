#include "sim/tip_force_schedule.h"

#include <algorithm>
#include <numbers>

namespace filosim {
namespace {

Vec3 rest_tip_tangent(const FilopodiumGeometry& f) {
  const Eigen::Index n = f.rest_positions.cols();
  return (f.rest_positions.col(n - 1) - f.rest_positions.col(n - 2)).normalized();
}

Vec3 draw_direction(const FilopodiumGeometry& f, RandomStream& r) {
  switch (f.tip_force.direction) {
    case TipDirection::tangent: return rest_tip_tangent(f);
    case TipDirection::vector: return f.tip_force.direction_vector.normalized();
    case TipDirection::random: return r.unit_vector();
    case TipDirection::lateral: break;
  }
  const Vec3 t = rest_tip_tangent(f);
  // An orthonormal pair perpendicular to the tangent, then a uniform azimuth.
  const Vec3 helper = std::abs(t.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = t.cross(helper).normalized();
  const Vec3 v = t.cross(u);
  const double phi = r.uniform(0.0, 2.0 * std::numbers::pi);
  return std::cos(phi) * u + std::sin(phi) * v;
}

}  // namespace

TipForceSchedule::TipForceSchedule(const FilopodiumGeometry& f, int frames, RandomStream r) {
  int frame = 0;
  do {
    change_frames_.push_back(frame);
    forces_.push_back(f.tip_force_pn * draw_direction(f, r));
    if (!f.tip_force.periodic) break;
    frame += static_cast<int>(
        r.uniform_int(f.tip_force.period_frames.min, f.tip_force.period_frames.max));
  } while (frame < frames);
}

TipForceSchedule TipForceSchedule::none() {
  TipForceSchedule s;
  s.change_frames_ = {0};
  s.forces_ = {Vec3::Zero()};
  return s;
}

std::vector<TipForceSchedule> tip_force_schedules(const Scene& scene, const Geometry& geometry) {
  const RandomStream stream = RandomStream(scene.info.seed).child("tip_force");
  std::vector<TipForceSchedule> out;
  for (const FilopodiumGeometry& f : geometry.filopodia) {
    if (scene.effects.tip_forces && f.tip_force.present) {
      out.emplace_back(f, scene.info.frames,
                       stream.child("cell", static_cast<std::uint64_t>(f.cell))
                           .child("filopodium", static_cast<std::uint64_t>(f.index_in_cell)));
    } else {
      out.push_back(TipForceSchedule::none());
    }
  }
  return out;
}

Vec3 TipForceSchedule::force_during_frame(int frame) const {
  const auto upper = std::upper_bound(change_frames_.begin(), change_frames_.end(), frame);
  return forces_[static_cast<std::size_t>(upper - change_frames_.begin()) - 1];
}

}  // namespace filosim

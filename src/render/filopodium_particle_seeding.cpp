#include "render/filopodium_particle_seeding.h"

#include <algorithm>
#include <cassert>

namespace filosim {
namespace {

// The chord parameter of p's closest point on [a, b], in [0, 1].
double chord_parameter(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double l2 = d.squaredNorm();
  return l2 > 0.0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
}

bool in_lower_capsule(const Mat3X& x, int e, const Vec3& p, double r) {
  for (int j = 0; j < e; ++j) {
    if (distance_to_segment(p, x.col(j), x.col(j + 1)) <= r) return true;
  }
  return false;
}

void seed_element(const FilopodiumGeometry& f, int e, const CellTextureDensity& density,
                  const TetLocator& body, RandomStream r, BeamParticles& out) {
  const Mat3X& x = f.rest_positions;
  const double radius = f.radius_um;
  const Vec3 a = x.col(e), b = x.col(e + 1);
  const double length = (b - a).norm();
  // An orthonormal box frame around the chord (a zero-length element is a ball: any frame).
  const Mat3 frame =
      (length > 0.0 ? Quat::FromTwoVectors(Vec3::UnitX(), (b - a) / length) : f.rest_rotations[e])
          .toRotationMatrix();
  const double max_density = density.filopodium_brightness() * density.max_body_density();
  const double box_volume = (length + 2.0 * radius) * 4.0 * radius * radius;
  const std::int64_t candidates = r.poisson(max_density * box_volume);
  for (std::int64_t c = 0; c < candidates; ++c) {
    const Vec3 local(r.uniform(-radius, length + radius), r.uniform(-radius, radius),
                     r.uniform(-radius, radius));
    const double keep = r.uniform() * max_density;
    const Vec3 p = a + frame * local;
    if (distance_to_segment(p, a, b) > radius) continue;
    if (!(keep < density.filopodium_brightness() * density.body_density(p))) continue;
    if (in_lower_capsule(x, e, p, radius) || body.locate(p).has_value()) continue;
    const double s = chord_parameter(p, a, b);
    const Vec3 offset = beam_frame(f.rest_rotations, e, s).conjugate() * (p - (a + s * (b - a)));
    out.push_back(e, s, offset);
  }
}

}  // namespace

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const double s = chord_parameter(p, a, b);
  return (p - (a + s * (b - a))).norm();
}

BeamParticles seed_filopodium_particles(const FilopodiumGeometry& filopodium,
                                        const CellTextureDensity& density, const TetLocator& body,
                                        const RandomStream& stream) {
  assert(filopodium.rest_rotations.size() ==
         static_cast<std::size_t>(filopodium.rest_positions.cols()));
  BeamParticles out;
  const int elements = static_cast<int>(filopodium.node_count()) - 1;
  for (int e = 0; e < elements; ++e) {
    seed_element(filopodium, e, density, body, stream.at(static_cast<std::uint64_t>(e)), out);
  }
  return out;
}

}  // namespace filosim

#include "common/gradient_noise.h"

#include <algorithm>
#include <cmath>

namespace filosim {
namespace {

double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
double lerp(double t, double a, double b) { return a + t * (b - a); }

// The 12 edge directions of a cube (Perlin 2002), as gradient · offset.
double gradient_dot(std::uint64_t hash, double x, double y, double z) {
  switch (hash % 12) {
    case 0: return x + y;
    case 1: return -x + y;
    case 2: return x - y;
    case 3: return -x - y;
    case 4: return x + z;
    case 5: return -x + z;
    case 6: return x - z;
    case 7: return -x - z;
    case 8: return y + z;
    case 9: return -y + z;
    case 10: return y - z;
    default: return -y - z;
  }
}

std::uint64_t hash_lattice(std::uint64_t key, std::int64_t i, std::int64_t j, std::int64_t k) {
  std::uint64_t h = key;
  for (const std::int64_t c : {i, j, k}) {
    h ^= static_cast<std::uint64_t>(c) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h = (h ^ (h >> 31)) * 0xbf58476d1ce4e5b9ULL;
  }
  return (h ^ (h >> 29)) >> 7;
}

}  // namespace

GradientNoise::GradientNoise(RandomStream stream) : key_(stream.next_u64()) {}

double GradientNoise::value(const Vec3& p) const {
  const double fx = std::floor(p.x()), fy = std::floor(p.y()), fz = std::floor(p.z());
  const auto i = static_cast<std::int64_t>(fx), j = static_cast<std::int64_t>(fy),
             k = static_cast<std::int64_t>(fz);
  const double x = p.x() - fx, y = p.y() - fy, z = p.z() - fz;
  const double u = fade(x), v = fade(y), w = fade(z);
  const auto g = [&](int di, int dj, int dk) {
    return gradient_dot(hash_lattice(key_, i + di, j + dj, k + dk), x - di, y - dj, z - dk);
  };
  const double n =
      lerp(w, lerp(v, lerp(u, g(0, 0, 0), g(1, 0, 0)), lerp(u, g(0, 1, 0), g(1, 1, 0))),
           lerp(v, lerp(u, g(0, 0, 1), g(1, 0, 1)), lerp(u, g(0, 1, 1), g(1, 1, 1))));
  // |n| <= 1 holds for these gradients up to rounding; the clamp keeps the documented range.
  return std::clamp(n, -1.0, 1.0);
}

double GradientNoise::fractal(const Vec3& p, double feature_size, int octaves,
                              double persistence) const {
  double sum = 0.0, amplitude = 1.0, norm = 0.0, frequency = 1.0 / feature_size;
  for (int o = 0; o < octaves; ++o) {
    // Offsetting each octave decorrelates the octaves' lattice zeros.
    sum += amplitude * value(p * frequency + Vec3::Constant(17.3 * o));
    norm += amplitude;
    amplitude *= persistence;
    frequency *= 2.0;
  }
  return norm > 0.0 ? std::clamp(sum / norm, -1.0, 1.0) : 0.0;
}

}  // namespace filosim

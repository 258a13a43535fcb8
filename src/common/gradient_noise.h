#pragma once
// Seeded 3D gradient noise (Perlin's improved noise, SIGGRAPH 2002) and its fractal sum.
// Used for the smooth roughness of cell bodies (geometry) and for the fluorescence texture
// (render). Lattice gradients come from hashing the lattice point with the stream's key, so the
// noise has no period and depends only on the seed stream.
#include <cstdint>

#include "common/random.h"
#include "common/types.h"

namespace filosim {

class GradientNoise {
 public:
  /// The lattice gradients are drawn from `stream` (its first number is the key).
  explicit GradientNoise(RandomStream stream);

  /// Noise at p (lattice spacing 1): smooth (C² fade), 0 at lattice points, in [−1, 1].
  double value(const Vec3& p) const;

  /// Fractal sum over `octaves` (>= 1): Σ_o persistenceᵒ · value(2ᵒ p / feature_size), divided
  /// by Σ_o persistenceᵒ, so it stays in [−1, 1]; the base wavelength is feature_size (> 0).
  double fractal(const Vec3& p, double feature_size, int octaves, double persistence) const;

 private:
  std::uint64_t key_;
};

}  // namespace filosim

#pragma once
// Seeded, counter-based random streams (Random123 Philox4x64-10).
//
// Nothing in filosim is random without a seed (docs/scene-format.md): every random choice draws
// from a named substream of the scene's master seed, e.g.
//   RandomStream(seed).child("cell", 3).child("filopodium", 2)
// so adding a cell changes no other cell's numbers. Streams are counter based: `at(i)` gives the
// i-th member of a family (a voxel, a particle) without advancing anything, so parallel loops
// draw the same numbers whatever the thread count.
#include <cstdint>
#include <string_view>

#include "common/types.h"

namespace filosim {

class RandomStream {
 public:
  /// The root stream of a master seed.
  explicit RandomStream(std::uint64_t seed);

  /// An independent named substream; the same (parent, name, index) always gives the same one.
  RandomStream child(std::string_view name, std::uint64_t index = 0) const;
  /// Member `index` of a family of streams sharing this stream's key (cheap; for parallel use).
  RandomStream at(std::uint64_t index) const;

  // Inline: the camera draws a few of these per voxel for millions of voxels per frame.
  std::uint64_t next_u64() {
    if (buffered_ == 0) refill();
    return buffer_[4 - buffered_--];
  }
  /// in [0, 1), 53 random bits
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  /// in (0, 1)
  double uniform_open() { return (static_cast<double>(next_u64() >> 11) + 0.5) * 0x1.0p-53; }
  double uniform(double lo, double hi);                        ///< in [lo, hi)
  std::int64_t uniform_int(std::int64_t lo, std::int64_t hi);  ///< in [lo, hi], inclusive
  double normal();                                             ///< standard normal (Box–Muller)
  double normal(double mean, double sd) { return mean + sd * normal(); }
  /// Poisson variate of the given mean (>= 0): exact, by multiplication below mean 10 and
  /// Hörmann's transformed rejection (PTRS, 1993) above.
  std::int64_t poisson(double mean);
  /// poisson(mean) for 0 < mean < 10, with `exp_minus_mean` = exp(−mean) given, for a mean
  /// drawn many times (the camera's dark current): Knuth's multiplication, the same draws.
  std::int64_t poisson_by_multiplication(double exp_minus_mean);
  Vec3 unit_vector();  ///< uniform on the unit sphere

 private:
  RandomStream(std::uint64_t k0, std::uint64_t k1, std::uint64_t family_index);
  void refill();

  std::uint64_t key_[2];
  std::uint64_t family_index_;
  std::uint64_t block_ = 0;
  std::uint64_t buffer_[4] = {0, 0, 0, 0};
  int buffered_ = 0;
  // The second normal of a Box–Muller pair, r sin φ, evaluated only when it is asked for: most
  // streams draw one (the camera's read-out noise, one stream per voxel).
  double spare_radius_ = 0.0;
  double spare_angle_ = 0.0;
  bool has_spare_normal_ = false;
};

}  // namespace filosim

#include "common/random.h"

#include <Random123/philox.h>

#include <cassert>
#include <cmath>
#include <numbers>

namespace filosim {
namespace {

// SplitMix64's finaliser: a bijective mixer, so distinct inputs give distinct keys.
std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// FNV-1a: a stable hash of a substream's name, the same on every platform and build.
std::uint64_t hash_name(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : name) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace

RandomStream::RandomStream(std::uint64_t seed) : RandomStream(mix64(seed), mix64(~seed), 0) {}

RandomStream::RandomStream(std::uint64_t k0, std::uint64_t k1, std::uint64_t family_index)
    : key_{k0, k1}, family_index_(family_index) {}

RandomStream RandomStream::child(std::string_view name, std::uint64_t index) const {
  const std::uint64_t h = hash_name(name);
  const std::uint64_t k0 = mix64(key_[0] ^ mix64(h ^ family_index_));
  const std::uint64_t k1 = mix64(key_[1] + mix64(index + 0x632be59bd9b4e019ULL * h));
  return RandomStream(k0, k1, 0);
}

RandomStream RandomStream::at(std::uint64_t index) const {
  return RandomStream(key_[0], key_[1], index);
}

void RandomStream::refill() {
  r123::Philox4x64 philox;
  const r123::Philox4x64::ctr_type ctr = {{block_, family_index_, 0, 0}};
  const r123::Philox4x64::key_type key = {{key_[0], key_[1]}};
  const auto out = philox(ctr, key);
  for (int i = 0; i < 4; ++i) buffer_[i] = out.v[i];
  buffered_ = 4;
  ++block_;
}

double RandomStream::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

std::int64_t RandomStream::uniform_int(std::int64_t lo, std::int64_t hi) {
  assert(hi >= lo);
  const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
  if (span == 0) return static_cast<std::int64_t>(next_u64());  // the full 64-bit range
  // Rejection removes the modulo bias.
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % span;
  std::uint64_t r;
  do {
    r = next_u64();
  } while (r >= limit);
  return lo + static_cast<std::int64_t>(r % span);
}

double RandomStream::normal() {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return spare_radius_ * std::sin(spare_angle_);
  }
  const double r = std::sqrt(-2.0 * std::log(uniform_open()));
  const double phi = 2.0 * std::numbers::pi * uniform();
  spare_radius_ = r;
  spare_angle_ = phi;
  has_spare_normal_ = true;
  return r * std::cos(phi);
}

std::int64_t RandomStream::poisson(double mean) {
  assert(mean >= 0.0 && std::isfinite(mean));
  if (mean <= 0.0) return 0;
  if (mean < 10.0) return poisson_by_multiplication(std::exp(-mean));
  // PTRS: W. Hörmann, "The transformed rejection method for generating Poisson random
  // variables", Insurance: Mathematics and Economics 12 (1993) 39–45.
  const double smu = std::sqrt(mean);
  const double b = 0.931 + 2.53 * smu;
  const double a = -0.059 + 0.02483 * b;
  const double inv_alpha = 1.1239 + 1.1328 / (b - 3.4);
  const double vr = 0.9277 - 3.6224 / (b - 2.0);
  const double log_mean = std::log(mean);
  for (;;) {
    const double u = uniform() - 0.5;
    const double v = uniform_open();
    const double us = 0.5 - std::abs(u);
    const double k = std::floor((2.0 * a / us + b) * u + mean + 0.43);
    if (us >= 0.07 && v <= vr) return static_cast<std::int64_t>(k);
    if (k < 0.0 || (us < 0.013 && v > us)) continue;
    if (std::log(v) + std::log(inv_alpha) - std::log(a / (us * us) + b) <=
        -mean + k * log_mean - std::lgamma(k + 1.0)) {
      return static_cast<std::int64_t>(k);
    }
  }
}

std::int64_t RandomStream::poisson_by_multiplication(double exp_minus_mean) {
  // Knuth: count uniforms until their product drops below exp(-mean).
  std::int64_t k = 0;
  double product = uniform_open();
  while (product > exp_minus_mean) {
    ++k;
    product *= uniform_open();
  }
  return k;
}

Vec3 RandomStream::unit_vector() {
  const double z = uniform(-1.0, 1.0);
  const double phi = 2.0 * std::numbers::pi * uniform();
  const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {s * std::cos(phi), s * std::sin(phi), z};
}

}  // namespace filosim

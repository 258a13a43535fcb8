#include "render/texture_density.h"

#include <oneapi/tbb/parallel_for.h>

#include <cmath>
#include <vector>

#include "common/error.h"

namespace filosim {
namespace {

void require(bool ok, const char* key, const char* what) {
  if (!ok) throw InputError({"", 0, 0, std::string("texture.") + key}, what);
}

// ∫ n over one tetrahedron by the symmetric 4-point rule (exact for quadratics).
double integrate_noise(const GradientNoise& noise, const TextureSpec& spec, const Vec3 (&x)[4]) {
  constexpr double a = 0.5854101966249685, b = 0.1381966011250105;
  double sum = 0.0;
  for (int q = 0; q < 4; ++q) {
    Vec3 p = Vec3::Zero();
    for (int i = 0; i < 4; ++i) p += (i == q ? a : b) * x[i];
    sum += noise.fractal(p, spec.feature_size_um, spec.octaves, spec.persistence);
  }
  return 0.25 * sum * tet_volume(x[0], x[1], x[2], x[3]);
}

}  // namespace

void validate_texture_spec(const TextureSpec& spec) {
  require(spec.noise == "perlin", "noise", "only \"perlin\" noise is implemented");
  require(spec.feature_size_um > 0.0 && std::isfinite(spec.feature_size_um), "feature_size",
          "must be a positive length");
  require(spec.octaves >= 1, "octaves", "must be at least 1");
  require(spec.persistence > 0.0 && std::isfinite(spec.persistence), "persistence",
          "must be positive");
  require(spec.contrast >= 0.0 && spec.contrast < 1.0, "contrast", "must lie in [0, 1)");
  require(spec.particles_per_um3 >= 0.0 && std::isfinite(spec.particles_per_um3),
          "particles_per_um3", "must be a finite density >= 0");
  require(spec.filopodium_brightness >= 0.0 && std::isfinite(spec.filopodium_brightness),
          "filopodium_brightness", "must be finite and >= 0");
}

CellTextureDensity::CellTextureDensity(const TextureSpec& spec, const TetMesh& body,
                                       RandomStream noise_stream)
    : spec_(spec), noise_(noise_stream) {
  validate_texture_spec(spec);
  const Eigen::Index m = body.tet_count();
  std::vector<double> integral(static_cast<std::size_t>(m)), volume(integral.size());
  tbb::parallel_for(Eigen::Index{0}, m, [&](Eigen::Index t) {
    Vec3 x[4];
    for (int i = 0; i < 4; ++i) x[i] = body.rest_positions.col(body.tets(i, t));
    integral[t] = integrate_noise(noise_, spec_, x);
    volume[t] = tet_volume(x[0], x[1], x[2], x[3]);
  });
  // Summed in tet order, so ⟨n⟩ (and every particle drawn with it) is the same bit for bit
  // whatever the thread count.
  double total_integral = 0.0, total_volume = 0.0;
  for (Eigen::Index t = 0; t < m; ++t) {
    total_integral += integral[t];
    total_volume += volume[t];
  }
  mean_noise_ = total_volume > 0.0 ? total_integral / total_volume : 0.0;
  scale_ = spec_.particles_per_um3 / (1.0 + spec_.contrast * mean_noise_);
}

double CellTextureDensity::noise(const Vec3& rest_point_um) const {
  return noise_.fractal(rest_point_um, spec_.feature_size_um, spec_.octaves, spec_.persistence);
}

double CellTextureDensity::body_density(const Vec3& rest_point_um) const {
  return scale_ * (1.0 + spec_.contrast * noise(rest_point_um));
}

}  // namespace filosim

#pragma once
// The particle density requested inside one cell at rest (paper Sect. 2.4; docs/scene-format.md
// [texture]): fractal Perlin noise n ∈ [−1, 1] seeded per cell modulates a mean density,
//   ρ(x) = particles_per_um3 · (1 + contrast · n(x)) / (1 + contrast · ⟨n⟩),
// ⟨n⟩ being the noise's mean over the body. Dividing by 1 + contrast·⟨n⟩ makes the mean
// density over the body exactly particles_per_um3 ("mean particle density inside cells"),
// whatever part of the noise a cell happens to sample. Its filopodia take the same field times
// filopodium_brightness, so the texture is continuous across a root.
#include "common/gradient_noise.h"
#include "common/random.h"
#include "common/types.h"
#include "geometry/tet_mesh.h"
#include "scene/scene.h"

namespace filosim {

/// Throws InputError naming the [texture] key that is out of range.
void validate_texture_spec(const TextureSpec& spec);

class CellTextureDensity {
 public:
  /// The noise is drawn from `noise_stream`; ⟨n⟩ is integrated over the rest mesh with the
  /// 4-point (degree 2) rule per tetrahedron.
  CellTextureDensity(const TextureSpec& spec, const TetMesh& body, RandomStream noise_stream);

  /// The fractal noise at a rest position, in [−1, 1].
  double noise(const Vec3& rest_point_um) const;
  /// ρ(x) in the body [1/µm³].
  double body_density(const Vec3& rest_point_um) const;
  /// An upper bound of body_density everywhere (for thinning) [1/µm³].
  double max_body_density() const { return scale_ * (1.0 + spec_.contrast); }
  /// The volume mean of the noise over the body, ⟨n⟩.
  double mean_noise() const { return mean_noise_; }
  /// Filopodium density relative to the body's at the same point.
  double filopodium_brightness() const { return spec_.filopodium_brightness; }

 private:
  TextureSpec spec_;
  GradientNoise noise_;
  double mean_noise_ = 0.0;
  double scale_ = 0.0;  ///< particles_per_um3 / (1 + contrast · ⟨n⟩)
};

/// Volume of a tetrahedron given its nodes (positive if positively oriented) [µm³].
inline double tet_volume(const Vec3& x0, const Vec3& x1, const Vec3& x2, const Vec3& x3) {
  return (x1 - x0).cross(x2 - x0).dot(x3 - x0) / 6.0;
}

}  // namespace filosim

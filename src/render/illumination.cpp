#include "render/illumination.h"

#include <stdexcept>

#include <tbb/parallel_for.h>

#include "common/error.h"

namespace filosim {

Illumination::Illumination(const std::string& model, double falloff, int nx, int ny,
                           const Vec3& voxel_size_um)
    : nx_(nx), ny_(ny), field_(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny)) {
  if (model != "paraboloid") {
    throw InputError(SourceLocation{"", 0, 0, "microscope.illumination.model"},
                     "unknown illumination model \"" + model + "\" (expected \"paraboloid\")");
  }
  if (!(falloff >= 0.0 && falloff < 1.0)) {
    throw InputError(SourceLocation{"", 0, 0, "microscope.illumination.falloff"},
                     "must be in [0, 1)");
  }
  const double hw = 0.5 * nx_ * voxel_size_um.x();
  const double hh = 0.5 * ny_ * voxel_size_um.y();
  const double corner2 = hw * hw + hh * hh;
  for (int j = 0; j < ny_; ++j) {
    const double y = (j + 0.5) * voxel_size_um.y() - hh;
    for (int i = 0; i < nx_; ++i) {
      const double x = (i + 0.5) * voxel_size_um.x() - hw;
      field_[static_cast<std::size_t>(j) * nx_ + i] =
          static_cast<float>(1.0 - falloff * (x * x + y * y) / corner2);
    }
  }
}

void Illumination::apply(Volume& volume) const {
  if (volume.nx() != nx_ || volume.ny() != ny_) {
    throw std::invalid_argument("Illumination::apply: volume's xy grid differs from the field's");
  }
  tbb::parallel_for(0, volume.nz(), [&](int k) {
    for (int j = 0; j < ny_; ++j) {
      float* row = volume.row(j, k);
      const float* f = field_.data() + static_cast<std::size_t>(j) * nx_;
      for (int i = 0; i < nx_; ++i) row[i] *= f[i];
    }
  });
}

}  // namespace filosim

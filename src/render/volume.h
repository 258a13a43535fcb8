#pragma once
// Dense 3D images on a regular grid: the phantom, the PSF, the blurred and illuminated signal
// (float32) and the camera's grey levels (uint16), shared by phantom, optics and writers.
//
// Values are stored x fastest, then y, then z (the TIFF page order: pages are z slices).
// Voxel (i, j, k) covers the world box origin + [i, j, k] · voxel_size to
// origin + [i+1, j+1, k+1] · voxel_size (docs/outputs.md, "Images").
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "common/types.h"

namespace filosim {

template <class T>
class BasicVolume {
 public:
  using value_type = T;

  BasicVolume() = default;
  /// `dims` voxels per axis (>= 0), `voxel_size_um` edge lengths (> 0), `origin_um` the lower
  /// corner of voxel (0, 0, 0); every value set to `fill`.
  explicit BasicVolume(const Vec3i& dims, const Vec3& voxel_size_um = Vec3::Ones(),
                       const Vec3& origin_um = Vec3::Zero(), T fill = T{})
      : dims_(dims),
        voxel_size_um_(voxel_size_um),
        origin_um_(origin_um),
        values_(count_of(dims), fill) {
    assert(dims.minCoeff() >= 0);
  }

  const Vec3i& dims() const { return dims_; }
  int nx() const { return dims_.x(); }
  int ny() const { return dims_.y(); }
  int nz() const { return dims_.z(); }
  std::size_t size() const { return values_.size(); }
  bool empty() const { return values_.empty(); }

  const Vec3& voxel_size_um() const { return voxel_size_um_; }
  const Vec3& origin_um() const { return origin_um_; }
  void set_voxel_size_um(const Vec3& v) { voxel_size_um_ = v; }
  void set_origin_um(const Vec3& o) { origin_um_ = o; }
  /// World position of the centre of voxel (i, j, k) [µm].
  Vec3 voxel_center_um(int i, int j, int k) const {
    return origin_um_ + (Vec3(i, j, k).array() + 0.5).matrix().cwiseProduct(voxel_size_um_);
  }

  /// Linear index of voxel (i, j, k): x fastest.
  std::size_t index(int i, int j, int k) const {
    assert(i >= 0 && i < nx() && j >= 0 && j < ny() && k >= 0 && k < nz());
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(ny()) +
            static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(nx()) +
           static_cast<std::size_t>(i);
  }
  T& operator()(int i, int j, int k) { return values_[index(i, j, k)]; }
  const T& operator()(int i, int j, int k) const { return values_[index(i, j, k)]; }
  T& operator[](std::size_t n) { return values_[n]; }
  const T& operator[](std::size_t n) const { return values_[n]; }

  /// One x row: voxels (0..nx−1, j, k), contiguous.
  T* row(int j, int k) { return values_.data() + index(0, j, k); }
  const T* row(int j, int k) const { return values_.data() + index(0, j, k); }

  T* data() { return values_.data(); }
  const T* data() const { return values_.data(); }
  std::span<T> values() { return values_; }
  std::span<const T> values() const { return values_; }

  /// Same grid (dims, voxel size, origin) as `o`.
  template <class U>
  bool same_grid(const BasicVolume<U>& o) const {
    return dims_ == o.dims() && voxel_size_um_ == o.voxel_size_um() && origin_um_ == o.origin_um();
  }

 private:
  static std::size_t count_of(const Vec3i& d) {
    if (d.minCoeff() <= 0) return 0;
    return static_cast<std::size_t>(d.x()) * static_cast<std::size_t>(d.y()) *
           static_cast<std::size_t>(d.z());
  }

  Vec3i dims_ = Vec3i::Zero();
  Vec3 voxel_size_um_ = Vec3::Ones();
  Vec3 origin_um_ = Vec3::Zero();
  std::vector<T> values_;
};

/// float32 images: phantom (particles per voxel), PSF, blurred and illuminated signal.
using Volume = BasicVolume<float>;
/// Camera grey levels (8-, 12- and 16-bit frames) and label masks.
using VolumeU16 = BasicVolume<std::uint16_t>;
using VolumeU8 = BasicVolume<std::uint8_t>;

/// Sum of all values, accumulated in double in index order (the same result on every run).
double volume_sum(const Volume& v);
/// Largest value (−inf for an empty volume).
float volume_max(const Volume& v);

}  // namespace filosim

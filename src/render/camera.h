#pragma once
// The camera model of docs/scene-format.md ([microscope], camera.*), per output voxel, with s the
// blurred, illuminated phantom integrated over the voxel (particles), each term present only
// when its effect is on:
//   photons   = photons_per_particle · s + background                    ("background")
//   electrons = Poisson(QE · photons)                                     ("shot-noise"; else QE ·
//   photons)
//             + Poisson(dark_current)                                     ("dark-current")
//             + Normal(0, readout_noise²)                                 ("readout-noise")
//   grey      = clip(round(gain · electrons + offset), 0, 2^bit_depth − 1)
// Rounding is to nearest, halves up. Shot noise is Poisson of the expected count itself (the
// predecessor's variance √s was wrong). Each voxel draws from its own member
// stream.child("frame", f).at(voxel index) of the camera's stream, so a frame does not depend
// on the number of threads or on the order in which voxels are visited.
#include <cstdint>

#include "common/random.h"
#include "render/volume.h"
#include "scene/scene.h"

namespace filosim {

class Camera {
 public:
  /// Throws InputError (microscope.camera.*) unless photons_per_particle, background,
  /// dark_current, readout_noise >= 0, quantum_efficiency in [0, 1], gain > 0, offset finite
  /// and bit_depth one of 8, 12, 16.
  Camera(const CameraSpec& spec, const OpticsEffects& effects, RandomStream stream);

  /// Grey levels of frame `frame` from the signal (particles per output voxel). Negative
  /// signal (round-off of the FFT blur, ~1e-7) counts as 0. `grey` gets signal's grid.
  void expose(const Volume& signal, std::uint64_t frame, VolumeU16& grey) const;
  VolumeU16 expose(const Volume& signal, std::uint64_t frame) const {
    VolumeU16 grey;
    expose(signal, frame, grey);
    return grey;
  }

  int bit_depth() const { return spec_.bit_depth; }
  /// 2^bit_depth − 1.
  int max_grey() const { return (1 << spec_.bit_depth) - 1; }

 private:
  double grey_of(double signal, RandomStream& voxel_stream) const;

  std::int64_t dark_electrons(RandomStream& voxel_stream) const;

  CameraSpec spec_;
  OpticsEffects effects_;
  RandomStream stream_;
  double exp_minus_dark_;  // exp(−dark_current), once instead of once per voxel
};

/// An 8-bit camera's frame as uint8 for writing (values <= 255 by construction of Camera).
VolumeU8 narrow_to_u8(const VolumeU16& grey);

}  // namespace filosim

#pragma once
// The texture of a scene (paper Sect. 2.4): every cell's and filopodium's fluorescent
// particles, seeded once in the rest geometry, and their positions in any Frame.
#include <cstdint>
#include <vector>

#include "common/types.h"
#include "geometry/cell_geometry.h"
#include "geometry/frame.h"
#include "render/particle_cloud.h"
#include "scene/scene.h"

namespace filosim {

/// run.json "texture.particles" of one cell.
struct CellParticleCount {
  int label = 0;
  std::int64_t body = 0;       ///< particles in the cell body
  std::int64_t filopodia = 0;  ///< particles in all its filopodia
  std::int64_t total() const { return body + filopodia; }
};

class Texture {
 public:
  /// Seeds every cell body and filopodium of `geometry` at rest (texture_density.h,
  /// body_particle_seeding.h, filopodium_particle_seeding.h). Streams, from
  /// cell = RandomStream(seed).child("texture").child("cell", label):
  ///   noise: cell.child("noise"); body: cell.child("body").at(tet);
  ///   filopodium: cell.child("filopodium", index_in_cell).at(element).
  /// Filopodia are named within their cell (not by their scene-wide label), so adding a
  /// filopodium to one cell changes no other cell's texture. Throws InputError for an invalid
  /// spec, std::invalid_argument for a filopodium whose cell is not in `geometry`.
  Texture(const Geometry& geometry, const TextureSpec& spec, std::uint64_t seed);

  /// Particle positions in `frame` [µm] (resized to particle_count()): bodies in cell order,
  /// then filopodia in filopodium order (offsets below). Parallel; exact for any thread count.
  /// Throws std::invalid_argument if the frame does not match the geometry.
  void positions(const Frame& frame, ParticlePositions& out) const;

  std::int64_t particle_count() const { return total_; }
  const std::vector<CellParticleCount>& counts() const { return counts_; }
  double seeding_seconds() const { return seeding_seconds_; }

  const std::vector<BodyParticles>& body_particles() const { return bodies_; }
  const std::vector<BeamParticles>& filopodium_particles() const { return filopodia_; }
  /// Index of the first particle of cell c's body / filopodium f's tube in positions().
  std::size_t body_offset(std::size_t c) const { return body_offset_[c]; }
  std::size_t filopodium_offset(std::size_t f) const { return filopodium_offset_[f]; }

 private:
  void check_frame(const Frame& frame) const;
  /// Offsets and per-cell counts; owner[f] is the index of filopodium f's cell.
  void index_particles(const Geometry& geometry, const std::vector<std::size_t>& owner);

  std::vector<Mat4Xi> tets_;             ///< per cell, the rest mesh's tetrahedra
  std::vector<Eigen::Index> nodes_;      ///< per cell, node count
  std::vector<Eigen::Index> fil_nodes_;  ///< per filopodium, node count
  std::vector<BodyParticles> bodies_;
  std::vector<BeamParticles> filopodia_;
  std::vector<std::size_t> body_offset_, filopodium_offset_;
  std::vector<CellParticleCount> counts_;
  std::int64_t total_ = 0;
  double seeding_seconds_ = 0.0;
};

}  // namespace filosim

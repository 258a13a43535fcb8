#include "render/texture.h"

#include <oneapi/tbb/parallel_for.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "common/stopwatch.h"
#include "geometry/tet_locator.h"
#include "render/body_particle_seeding.h"
#include "render/filopodium_particle_seeding.h"
#include "render/texture_density.h"

namespace filosim {
namespace {

std::size_t cell_index(const Geometry& g, int label) {
  for (std::size_t c = 0; c < g.cells.size(); ++c) {
    if (g.cells[c].label == label) return c;
  }
  throw std::invalid_argument("texture: filopodium of cell " + std::to_string(label) +
                              ", which the geometry does not have");
}

}  // namespace

Texture::Texture(const Geometry& geometry, const TextureSpec& spec, std::uint64_t seed) {
  validate_texture_spec(spec);
  const Stopwatch clock;
  const RandomStream texture = RandomStream(seed).child("texture");
  const std::size_t cells = geometry.cells.size(), fils = geometry.filopodia.size();
  std::vector<std::unique_ptr<CellTextureDensity>> density(cells);
  bodies_.resize(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    const CellGeometry& cell = geometry.cells[c];
    const RandomStream stream = texture.child("cell", static_cast<std::uint64_t>(cell.label));
    density[c] = std::make_unique<CellTextureDensity>(spec, cell.mesh, stream.child("noise"));
    bodies_[c] = seed_body_particles(cell.mesh, *density[c], stream.child("body"));
    tets_.push_back(cell.mesh.tets);
    nodes_.push_back(cell.mesh.node_count());
  }
  // A locator per cell that has filopodia, to keep their particles out of the body.
  std::vector<std::size_t> owner(fils);
  std::vector<std::unique_ptr<TetLocator>> body(cells);
  for (std::size_t f = 0; f < fils; ++f) {
    owner[f] = cell_index(geometry, geometry.filopodia[f].cell);
    if (!body[owner[f]])
      body[owner[f]] = std::make_unique<TetLocator>(geometry.cells[owner[f]].mesh);
    fil_nodes_.push_back(geometry.filopodia[f].node_count());
  }
  filopodia_.resize(fils);
  tbb::parallel_for(std::size_t{0}, fils, [&](std::size_t f) {
    const FilopodiumGeometry& fil = geometry.filopodia[f];
    const RandomStream stream =
        texture.child("cell", static_cast<std::uint64_t>(fil.cell))
            .child("filopodium", static_cast<std::uint64_t>(fil.index_in_cell));
    filopodia_[f] = seed_filopodium_particles(fil, *density[owner[f]], *body[owner[f]], stream);
  });
  index_particles(geometry, owner);
  seeding_seconds_ = clock.seconds();
}

void Texture::index_particles(const Geometry& geometry, const std::vector<std::size_t>& owner) {
  for (std::size_t c = 0; c < bodies_.size(); ++c) {
    body_offset_.push_back(static_cast<std::size_t>(total_));
    total_ += static_cast<std::int64_t>(bodies_[c].size());
    counts_.push_back({geometry.cells[c].label, static_cast<std::int64_t>(bodies_[c].size()), 0});
  }
  for (std::size_t f = 0; f < filopodia_.size(); ++f) {
    filopodium_offset_.push_back(static_cast<std::size_t>(total_));
    total_ += static_cast<std::int64_t>(filopodia_[f].size());
    counts_[owner[f]].filopodia += static_cast<std::int64_t>(filopodia_[f].size());
  }
}

void Texture::check_frame(const Frame& frame) const {
  bool ok = frame.body_positions.size() == nodes_.size() &&
            frame.filopodium_positions.size() == fil_nodes_.size() &&
            frame.filopodium_rotations.size() == fil_nodes_.size();
  for (std::size_t c = 0; ok && c < nodes_.size(); ++c) {
    ok = frame.body_positions[c].cols() == nodes_[c];
  }
  for (std::size_t f = 0; ok && f < fil_nodes_.size(); ++f) {
    ok = frame.filopodium_positions[f].cols() == fil_nodes_[f] &&
         static_cast<Eigen::Index>(frame.filopodium_rotations[f].size()) == fil_nodes_[f];
  }
  if (!ok) {
    throw std::invalid_argument("texture: frame " + std::to_string(frame.index) +
                                " does not match the geometry the texture was seeded in");
  }
}

void Texture::positions(const Frame& frame, ParticlePositions& out) const {
  check_frame(frame);
  out.resize(static_cast<std::size_t>(total_));
  for (std::size_t c = 0; c < bodies_.size(); ++c) {
    body_particle_positions(bodies_[c], tets_[c], frame.body_positions[c], out, body_offset_[c]);
  }
  tbb::parallel_for(std::size_t{0}, filopodia_.size(), [&](std::size_t f) {
    beam_particle_positions(filopodia_[f], frame.filopodium_positions[f],
                            frame.filopodium_rotations[f], out, filopodium_offset_[f]);
  });
}

}  // namespace filosim

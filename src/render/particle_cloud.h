#pragma once
// Fluorescent particles as structure-of-arrays, each stored by its embedding in the rest
// geometry, so that every frame's positions follow deformation, bending and twist exactly
// (paper Sect. 2.4, docs/architecture.md "Rendering").
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/types.h"

namespace filosim {

/// Particles fixed in the tetrahedra of one cell body:
/// x = x0 + b1 (x1 − x0) + b2 (x2 − x0) + b3 (x3 − x0), x_i the nodes of tets(·, tet).
struct BodyParticles {
  std::vector<std::int32_t> tet;
  std::vector<double> b1, b2, b3;  ///< barycentric weights of tet nodes 1…3, >= 0, sum <= 1

  std::size_t size() const { return tet.size(); }
  void push_back(std::int32_t t, double w1, double w2, double w3) {
    tet.push_back(t);
    b1.push_back(w1);
    b2.push_back(w2);
    b3.push_back(w3);
  }
  void append(const BodyParticles& o);
};

/// Particles fixed in the beam elements of one filopodium. Element e joins nodes e and e+1;
/// a particle sits at arc parameter s on its chord, displaced by an offset given in the
/// element's frame at s, the slerp of the two node rotations:
///   x = (1 − s) x_e + s x_{e+1} + slerp(q_e, q_{e+1}, s) · offset.
struct BeamParticles {
  std::vector<std::int32_t> element;
  std::vector<double> s;            ///< arc parameter in [0, 1]
  std::vector<double> offset_x_um;  ///< offset along the frame's local x (tangent) [µm]
  std::vector<double> offset_y_um;  ///< in the cross-section [µm]
  std::vector<double> offset_z_um;  ///< in the cross-section [µm]

  std::size_t size() const { return element.size(); }
  void push_back(std::int32_t e, double arc, const Vec3& offset_um) {
    element.push_back(e);
    s.push_back(arc);
    offset_x_um.push_back(offset_um.x());
    offset_y_um.push_back(offset_um.y());
    offset_z_um.push_back(offset_um.z());
  }
};

/// World positions of a set of particles [µm], one entry per particle.
struct ParticlePositions {
  std::vector<double> x, y, z;

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n) {
    x.resize(n);
    y.resize(n);
    z.resize(n);
  }
  Vec3 operator[](std::size_t i) const { return {x[i], y[i], z[i]}; }
};

/// Writes the body particles' positions, for the current node positions (3×n) of the mesh with
/// these tetrahedra (4×m), into out[first, first + particles.size()). Parallel over particles.
void body_particle_positions(const BodyParticles& particles, const Mat4Xi& tets,
                             const Eigen::Ref<const Mat3X>& node_positions, ParticlePositions& out,
                             std::size_t first);

/// The same for beam particles, from the current node positions 3×(k+1) and node rotations.
void beam_particle_positions(const BeamParticles& particles,
                             const Eigen::Ref<const Mat3X>& node_positions,
                             const std::vector<Quat>& node_rotations, ParticlePositions& out,
                             std::size_t first);

/// The frame of beam element e at arc parameter s ∈ [0, 1]: slerp of its node rotations.
inline Quat beam_frame(const std::vector<Quat>& node_rotations, int e, double s) {
  return node_rotations[e].slerp(s, node_rotations[e + 1]);
}

}  // namespace filosim

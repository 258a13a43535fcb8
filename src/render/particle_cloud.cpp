#include "render/particle_cloud.h"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include <cassert>

namespace filosim {
namespace {

// Particles per task: large enough that scheduling costs nothing next to the arithmetic.
constexpr std::size_t kGrain = 4096;

}  // namespace

void BodyParticles::append(const BodyParticles& o) {
  tet.insert(tet.end(), o.tet.begin(), o.tet.end());
  b1.insert(b1.end(), o.b1.begin(), o.b1.end());
  b2.insert(b2.end(), o.b2.begin(), o.b2.end());
  b3.insert(b3.end(), o.b3.begin(), o.b3.end());
}

void body_particle_positions(const BodyParticles& particles, const Mat4Xi& tets,
                             const Eigen::Ref<const Mat3X>& node_positions, ParticlePositions& out,
                             std::size_t first) {
  assert(out.size() >= first + particles.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, particles.size(), kGrain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t p = r.begin(); p != r.end(); ++p) {
                        const auto t = tets.col(particles.tet[p]);
                        const Vec3 x0 = node_positions.col(t[0]);
                        // Differences from node 0, so that a translation of every node moves the
                        // particle by the same translation up to one rounding, whatever the
                        // weights.
                        const Vec3 x = x0 + particles.b1[p] * (node_positions.col(t[1]) - x0) +
                                       particles.b2[p] * (node_positions.col(t[2]) - x0) +
                                       particles.b3[p] * (node_positions.col(t[3]) - x0);
                        out.x[first + p] = x.x();
                        out.y[first + p] = x.y();
                        out.z[first + p] = x.z();
                      }
                    });
}

void beam_particle_positions(const BeamParticles& particles,
                             const Eigen::Ref<const Mat3X>& node_positions,
                             const std::vector<Quat>& node_rotations, ParticlePositions& out,
                             std::size_t first) {
  assert(static_cast<Eigen::Index>(node_rotations.size()) == node_positions.cols());
  assert(out.size() >= first + particles.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, particles.size(), kGrain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t p = r.begin(); p != r.end(); ++p) {
                        const int e = particles.element[p];
                        const double s = particles.s[p];
                        const Vec3 a = node_positions.col(e), b = node_positions.col(e + 1);
                        const Vec3 offset(particles.offset_x_um[p], particles.offset_y_um[p],
                                          particles.offset_z_um[p]);
                        const Vec3 x = a + s * (b - a) + beam_frame(node_rotations, e, s) * offset;
                        out.x[first + p] = x.x();
                        out.y[first + p] = x.y();
                        out.z[first + p] = x.z();
                      }
                    });
}

}  // namespace filosim

#include "render/body_particle_seeding.h"

#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <cassert>
#include <vector>

namespace filosim {
namespace {

// Tetrahedra per task. Fixed (not derived from the thread count) and only a unit of work: the
// numbers drawn depend on the tetrahedron alone.
constexpr Eigen::Index kTetsPerBlock = 512;

void seed_tet(const TetMesh& mesh, Eigen::Index t, const CellTextureDensity& density,
              RandomStream r, BodyParticles& out) {
  Vec3 x[4];
  for (int i = 0; i < 4; ++i) x[i] = mesh.rest_positions.col(mesh.tets(i, t));
  const double volume = tet_volume(x[0], x[1], x[2], x[3]);
  assert(volume > 0.0 && "tetrahedra are positively oriented at rest");
  if (!(volume > 0.0)) return;
  const double max_density = density.max_body_density();
  const std::int64_t candidates = r.poisson(max_density * volume);
  for (std::int64_t c = 0; c < candidates; ++c) {
    const Vec4 b = uniform_barycentric(r);
    const Vec3 p = x[0] + b[1] * (x[1] - x[0]) + b[2] * (x[2] - x[0]) + b[3] * (x[3] - x[0]);
    if (r.uniform() * max_density < density.body_density(p)) {
      out.push_back(static_cast<std::int32_t>(t), b[1], b[2], b[3]);
    }
  }
}

}  // namespace

Vec4 uniform_barycentric(RandomStream& r) {
  double u[3] = {r.uniform(), r.uniform(), r.uniform()};
  std::sort(u, u + 3);
  return {u[0], u[1] - u[0], u[2] - u[1], 1.0 - u[2]};
}

BodyParticles seed_body_particles(const TetMesh& mesh, const CellTextureDensity& density,
                                  const RandomStream& stream) {
  const Eigen::Index m = mesh.tet_count();
  const Eigen::Index blocks = (m + kTetsPerBlock - 1) / kTetsPerBlock;
  std::vector<BodyParticles> per_block(static_cast<std::size_t>(blocks));
  tbb::parallel_for(Eigen::Index{0}, blocks, [&](Eigen::Index block) {
    const Eigen::Index end = std::min(m, (block + 1) * kTetsPerBlock);
    for (Eigen::Index t = block * kTetsPerBlock; t < end; ++t) {
      seed_tet(mesh, t, density, stream.at(static_cast<std::uint64_t>(t)), per_block[block]);
    }
  });
  BodyParticles all;
  for (const BodyParticles& b : per_block) all.append(b);
  return all;
}

}  // namespace filosim

#pragma once
// Seeding a cell body's particles once, at rest (paper Sect. 2.4).
#include "common/random.h"
#include "geometry/tet_mesh.h"
#include "render/particle_cloud.h"
#include "render/texture_density.h"

namespace filosim {

/// A Poisson particle process of intensity density.body_density(x) inside the rest mesh, each
/// particle embedded in its tetrahedron. Per tetrahedron t: a Poisson number of candidates of
/// mean max_body_density · volume(t), uniform in t, each kept with probability
/// body_density(x) / max_body_density (thinning, Lewis & Shedler 1979), which is exactly the
/// inhomogeneous process. Tetrahedron t draws from stream.at(t), so the result does not depend
/// on the thread count. Particles are in tetrahedron order.
BodyParticles seed_body_particles(const TetMesh& mesh, const CellTextureDensity& density,
                                  const RandomStream& stream);

/// Barycentric weights (b0, b1, b2, b3) uniform on the simplex, from three uniforms: the
/// spacings of the sorted uniforms.
Vec4 uniform_barycentric(RandomStream& r);

}  // namespace filosim

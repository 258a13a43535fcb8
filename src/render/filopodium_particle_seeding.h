#pragma once
// Seeding a filopodium's particles once, at rest (paper Sect. 2.4).
#include "common/random.h"
#include "geometry/filopodium_geometry.h"
#include "geometry/tet_locator.h"
#include "render/particle_cloud.h"
#include "render/texture_density.h"

namespace filosim {

/// A Poisson particle process of intensity filopodium_brightness · body_density(x) inside the
/// filopodium's tube at rest, the union of its elements' capsules (radius_um around each chord,
/// rounded ends, as collision and masks see it), minus its own body (`body`, the rest mesh of
/// the owning cell): near the root the tube overlaps the body, and the body's particles already
/// fill that part, so seeding it again would double the density there.
///
/// Element e draws from stream.at(e) a Poisson number of candidates uniform in the box around
/// its capsule and keeps those inside the capsule, in no capsule of a lower element (each point
/// of the union is seeded by one element), outside the body, and accepted by thinning. A
/// particle's embedding is its element, s = its projection on the chord clamped to [0, 1], and
/// its offset from the chord point in the element's rest frame at s (particle_cloud.h), so
/// |offset| <= radius_um: whatever the motion, it stays within the radius of its element.
BeamParticles seed_filopodium_particles(const FilopodiumGeometry& filopodium,
                                        const CellTextureDensity& density, const TetLocator& body,
                                        const RandomStream& stream);

/// Distance from p to the segment [a, b] [µm].
double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b);

}  // namespace filosim

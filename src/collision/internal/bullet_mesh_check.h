#pragma once
// The triangle meshes of a parsed .bullet file (plain, scaled or GImpact), checked before Bullet's
// importer copies them: it copies each part's vertices and indices by their counts and builds
// the mesh's tree from the indices unchecked (an index past the vertices crashed it: found by
// tools/fuzz bullet), and from an empty part past the end of its node array. A mesh must have
// parts, each part triangles, vertices and indices, each array the importer reads must hold its
// count, and every index must name one of its part's vertices.
#include <BulletCollision/CollisionShapes/btStridingMeshInterface.h>

#include <string>

#include "collision/internal/bullet_blocks.h"

namespace filosim {

/// Fails through `blocks` (naming `what`, e.g. "shape 2") where `mesh` is not whole as above.
void check_bullet_mesh(const btStridingMeshInterfaceData& mesh, const BulletBlocks& blocks,
                       const std::string& what);

}  // namespace filosim

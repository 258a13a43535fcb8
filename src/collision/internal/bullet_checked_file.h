#pragma once
// A parsed .bullet file, checked before Bullet's importer builds shapes and objects from it: the
// importer follows the parsed structs' pointers, counts and shape types unchecked, and damaged
// ones crashed it (found by tools/fuzz bullet: a mesh index past its vertices, a compound
// shape's unresolved child). What the importer reads must lie in the file's chunks
// (bullet_blocks.h), each shape's chunk must hold the struct its type names, and the meshes
// (bullet_mesh_check.h) and shapes (bullet_shape_check.h) must be whole. What filosim has no use
// for is dropped unread: constraints, the world's settings, stored BVH trees (Bullet rebuilds a
// mesh's tree from the checked mesh) and internal-edge maps.
#include <BulletFileLoader/btBulletFile.h>

#include "collision/internal/bullet_blocks.h"
#include "common/error.h"

namespace filosim {

/// A parsed file whose blocks (the parser's chunks) can be measured.
class CheckedBulletFile : public bParse::btBulletFile {
 public:
  CheckedBulletFile(char* bytes, int length) : btBulletFile(bytes, length) {}
  /// Throws InputError at `where` for the damage described above, and drops the parts filosim
  /// does not use. Call after parse(), before the importer's convertAllObjects.
  void check(const SourceLocation& where);

 private:
  BulletBlocks blocks(const SourceLocation& where);
  long memory_bytes(const bParse::bChunkInd& chunk) const;
};

}  // namespace filosim

#pragma once
// The collision shapes of a parsed .bullet file, checked before Bullet's importer converts them:
// it casts each shape's struct by the shape type the file names and follows its arrays and a
// compound's child pointers unchecked, converting a compound's children anew wherever they
// appear (an unresolved child pointer crashed it: found by tools/fuzz bullet). Each shape's
// chunk must hold the struct of its type, its arrays their counts, every compound child must
// be a shape, compounds must not hold themselves, nest deeper than 64 or expand to more than
// 100000 shapes. Stored BVH trees and internal-edge maps of triangle meshes are dropped.
#include <string>
#include <unordered_map>

#include "collision/internal/bullet_blocks.h"

struct btCollisionShapeData;
struct btCompoundShapeData;
struct btTriangleMeshShapeData;

namespace filosim {

class BulletShapeCheck {
 public:
  explicit BulletShapeCheck(const BulletBlocks& blocks) : blocks_(blocks) {}
  /// Checks `shape`, one of the file's shapes (named by `what`, e.g. "shape 2"), with all it holds.
  void check(btCollisionShapeData* shape, const std::string& what);

 private:
  // How many shapes the importer converts for `shape` (itself and its children, each time).
  long conversions(btCollisionShapeData* shape, const std::string& what, int depth);
  long children(btCompoundShapeData& compound, const std::string& what, int depth);
  void triangle_mesh(btTriangleMeshShapeData& mesh, const std::string& what);

  const BulletBlocks& blocks_;
  std::unordered_map<const btCollisionShapeData*, long> checked_;  ///< -1 while being checked
  long conversions_ = 0;
};

}  // namespace filosim

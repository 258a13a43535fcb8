#pragma once
// The triangle meshes of a parsed .bullet file, checked before Bullet's importer builds shapes
// from them: it follows their counts and indices unchecked, and a mesh whose indices point past
// its vertices crashed it (found by tools/fuzz bullet). Counts must not be negative, a part with
// triangles must have its vertex and index arrays, and every index must name one of its
// vertices. The arrays' lengths against the counts are not checked: after parsing, the resolved
// pointers no longer say how long the file's blocks behind them were.
#include <BulletFileLoader/btBulletFile.h>

#include "common/error.h"

namespace filosim {

/// A parsed file whose blocks (the parser's chunks) can be measured.
class CheckedBulletFile : public bParse::btBulletFile {
 public:
  CheckedBulletFile(char* bytes, int length) : btBulletFile(bytes, length) {}
  /// Throws InputError at `where` for a triangle mesh (plain, scaled or GImpact) that fails the
  /// checks above. Call after parse().
  void check_meshes(const SourceLocation& where);
};

}  // namespace filosim

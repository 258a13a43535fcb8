#include "collision/internal/bullet_blocks.h"

namespace filosim {

const BulletBlock& BulletBlocks::block(const void* data, const std::string& what) const {
  const auto found = blocks_.find(data);
  if (found == blocks_.end()) fail(what + " points to none of the file's chunks");
  return found->second;
}

bool BulletBlocks::holds_bytes(const void* data, long count, long element_bytes,
                               const std::string& what) const {
  if (data == nullptr) return false;
  const BulletBlock& b = block(data, what);
  if (b.name) fail(what + " points to a name, not to structs");
  if (b.bytes < count * element_bytes) {
    const std::string needs = count == 1 ? std::to_string(element_bytes) + " bytes"
                                         : std::to_string(count) + " elements of " +
                                               std::to_string(element_bytes) + " bytes";
    fail(what + " needs " + needs + "; its chunk holds " + std::to_string(b.bytes));
  }
  return true;
}

void BulletBlocks::check_name(const char* name, const std::string& what) const {
  // Any block ends with '\0': a name's chunk by the layout check, a struct block by bParse's
  // zeroed spare bytes.
  if (name != nullptr) block(name, what + "'s name");
}

void BulletBlocks::fail(const std::string& what) const {
  throw InputError(where_, "the .bullet file is damaged: " + what);
}

}  // namespace filosim

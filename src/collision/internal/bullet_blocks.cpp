#include "collision/internal/bullet_blocks.h"

namespace filosim {

bool BulletBlocks::holds_bytes(const void* data, long count, long element_bytes,
                               const std::string& what) const {
  if (data == nullptr) return false;
  const auto block = blocks_.find(data);
  if (block == blocks_.end()) fail(what + " points to none of the file's chunks");
  if (block->second.bytes < count * element_bytes) {
    const std::string needs = count == 1 ? std::to_string(element_bytes) + " bytes"
                                         : std::to_string(count) + " elements of " +
                                               std::to_string(element_bytes) + " bytes";
    fail(what + " needs " + needs + "; its chunk holds " + std::to_string(block->second.bytes));
  }
  return true;
}

void BulletBlocks::check_name(const char* name, const std::string& what) const {
  holds_bytes(name, 0, 1, what + "'s name");
}

void BulletBlocks::fail(const std::string& what) const {
  throw InputError(where_, "the .bullet file is damaged: " + what);
}

}  // namespace filosim

#pragma once
// The blocks of a parsed .bullet file, by their address in memory, and the checks of the
// pointers and counts that Bullet's importer follows unchecked. bParse copies each struct chunk
// into a block of its own and resolves a struct's pointers to those blocks; a pointer it cannot
// resolve keeps the file's raw value, which the importer then follows (found by tools/fuzz
// bullet: a compound shape's child). So a pointer is trusted here only where it starts a block,
// and an array only as far as its block reaches.
#include <cstddef>
#include <string>
#include <unordered_map>

#include "common/error.h"

namespace filosim {

/// One block: a chunk's structs as bParse stored them, or a name in the file's own bytes.
struct BulletBlock {
  long bytes = 0;     ///< its length in memory [bytes] (a name: its chunk's, '\0' at the end)
  bool name = false;  ///< a name: characters in the file's bytes, not aligned for any struct
};

/// The blocks by start address, and the checks built on them. Every failure is an InputError at
/// `where` saying "the .bullet file is damaged: " and what.
class BulletBlocks {
 public:
  explicit BulletBlocks(const SourceLocation& where) : where_(where) {}

  /// Records the block at `address`, replacing one recorded there before.
  void set(const void* address, BulletBlock block) { blocks_[address] = block; }

  /// Whether `data` starts a block of structs that holds `count` >= 0 elements of T; false where
  /// it is null. Fails (naming `what`) where it is not null and starts no block, a name or a
  /// shorter block.
  template <typename T>
  bool holds(const T* data, long count, const std::string& what) const {
    return holds_bytes(data, count, static_cast<long>(sizeof(T)), what);
  }
  bool holds_bytes(const void* data, long count, long element_bytes, const std::string& what) const;

  /// Checks a name pointer: null, or the start of a block (each ends with '\0').
  void check_name(const char* name, const std::string& what) const;

  [[noreturn]] void fail(const std::string& what) const;

 private:
  const BulletBlock& block(const void* data, const std::string& what) const;

  const SourceLocation& where_;
  std::unordered_map<const void*, BulletBlock> blocks_;
};

}  // namespace filosim

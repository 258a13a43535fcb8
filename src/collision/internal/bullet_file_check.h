#pragma once
// Bullet's file loader (bParse) trusts every count, offset and name in a .bullet file: a damaged
// or hostile file crashes it (found by tools/fuzz bullet). This check runs first and turns the
// damage it can see into an InputError: the file's layout must be the one btDefaultSerializer
// of this Bullet writes (header, chunks that fit the file and hold the structs they claim, one
// DNA, which must be this library's own). The counts and indices inside the structs, which the
// importer follows unchecked, are the parsed file's to check (bullet_checked_file.h).
#include <string>

#include "common/error.h"

namespace filosim {

/// Throws InputError at `where` unless `bytes` is laid out as described above.
void check_bullet_file_layout(const std::string& bytes, const SourceLocation& where);

}  // namespace filosim

#pragma once
// The .vtu and .msh targets differ only in the extension import_tet_mesh dispatches on: the
// reader and then the checks every imported body mesh passes.
#include "common/error.h"
#include "fuzz_input.h"
#include "geometry/mesh_import.h"

namespace filosim::fuzz {

inline int import_tet_mesh_from(const std::uint8_t* data, std::size_t size,
                                const std::string& extension) {
  try {
    import_tet_mesh(input_file(data, size, extension));
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace filosim::fuzz

// libFuzzer target: VTK .vtu body meshes (geometry/vtu_reader.cpp) and the import checks.
#include "fuzz_tet_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return filosim::fuzz::import_tet_mesh_from(data, size, ".vtu");
}

#pragma once
// The output folder of a run (OUTPUTS.md).
#include <filesystem>

namespace filosim {

/// Makes `out` ready for a run: creates it, or empties the outputs of an earlier filosim run in
/// it (recognised by its run.json). Refuses (InputError) a folder that holds other files, so a
/// mistyped -o never deletes a user's data.
void prepare_output_folder(const std::filesystem::path& out);

}  // namespace filosim

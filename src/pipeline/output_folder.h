#pragma once
// The output folder of a run (docs/outputs.md).
#include <filesystem>

namespace filosim {

/// Checks, changing nothing, that `out` can be made ready for a run (prepare_output_folder
/// would accept it): it is missing and its nearest existing ancestor is a folder, or it is an
/// empty folder, or it holds an earlier filosim run. Throws InputError otherwise, so a bad -o
/// is reported before any work is done.
void check_output_folder(const std::filesystem::path& out);

/// Makes `out` ready for a run: creates it, or empties the outputs of an earlier filosim run in
/// it (recognised by its run.json). Refuses (InputError) a folder that holds other files, so a
/// mistyped -o never deletes a user's data.
void prepare_output_folder(const std::filesystem::path& out);

}  // namespace filosim

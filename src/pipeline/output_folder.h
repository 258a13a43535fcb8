#pragma once
// The output folder of a run (docs/outputs.md): what may be written into, what may be replaced.
#include <filesystem>

namespace filosim {

/// The file filosim writes into an output folder before anything else: a folder that holds it
/// was made by filosim, even when the run was killed before it wrote its report.
inline constexpr const char* kOutputFolderMarker = ".filosim";

/// Checks, changing nothing, that `out` can be made ready (prepare_output_folder would accept
/// it): it is missing and its nearest existing ancestor is a folder, or it is an empty folder,
/// or it holds an earlier filosim output that finished or stopped (it has `report`, run.json
/// for a run, compare.json for a comparison), or, with `force`, any folder filosim wrote (it
/// has the marker). Throws InputError otherwise, so a bad -o is reported before any work is
/// done, and a folder filosim did not write is never touched; throws std::runtime_error (an I/O
/// failure) if `out` cannot be written: it is a file, or it or the folder it would be made in is
/// not writable.
void check_output_folder(const std::filesystem::path& out, bool force,
                         const char* report = "run.json");

/// Creates `out` if need be and writes the marker into it.
void mark_output_folder(const std::filesystem::path& out);

/// Checks, changing nothing, that `out` can be resumed into (filosim run --resume): a folder
/// with the marker that can be written. Throws InputError (`out` is not a filosim output
/// folder) or std::runtime_error (it cannot be written) otherwise.
void check_resumable_folder(const std::filesystem::path& out);

/// Removes the hidden temporary files that a kill left in `out` and its subfolders (files
/// being written when the process died, io/atomic_file.h): a resumed run writes them anew.
void remove_temporaries(const std::filesystem::path& out);

/// Makes `out` ready: creates it or empties it (after check_output_folder), and writes the
/// marker first, so that whatever stops the run later leaves a folder recognised as filosim's.
void prepare_output_folder(const std::filesystem::path& out, bool force,
                           const char* report = "run.json");

}  // namespace filosim

#pragma once
// Random valid scene files for the resolved-scene round-trip property test: every value drawn in
// its documented range, optional keys present or absent, names and file names with control
// characters, quotes, backslashes and non-ASCII text. The text is written here with its own
// escaping, independent of the writer under test.
#include <cstdint>
#include <filesystem>
#include <string>

namespace filosim::test {

/// Creates the mesh, obstacle and PSF files random scenes refer to (empty: the loader checks
/// only that they exist) in a temporary folder and returns it; file names include a space,
/// non-ASCII letters and a newline.
std::filesystem::path write_random_scene_files();

/// The scene text of the given seed (the same text for the same seed on every platform). Its
/// relative file names resolve against write_random_scene_files()'s folder.
std::string random_scene_text(std::uint64_t seed);

}  // namespace filosim::test

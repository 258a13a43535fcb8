#pragma once
// SHA-256 of a file's bytes (run.json records the scene's hash).
#include <filesystem>
#include <string>

namespace filosim {

/// Lower-case hex digest; throws std::runtime_error if the file cannot be read.
std::string sha256_of_file(const std::filesystem::path& path);
/// Lower-case hex digest of a byte string.
std::string sha256_of(const std::string& bytes);

}  // namespace filosim

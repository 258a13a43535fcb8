#pragma once
// The whole of a file as bytes, for tests that compare outputs.
#include <filesystem>
#include <string>

namespace filosim::test {

/// The file's bytes; empty if it cannot be read.
std::string file_contents(const std::filesystem::path& path);

}  // namespace filosim::test

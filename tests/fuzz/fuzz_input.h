#pragma once
// Shared by the fuzz targets: the readers that take a path get the input as a file.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace filosim::fuzz {

/// Writes the fuzzer's input to one temporary file per process and target (its name ends in
/// `extension`, which the readers dispatch on) and returns its path; each input overwrites it.
inline std::filesystem::path input_file(const std::uint8_t* data, std::size_t size,
                                        const std::string& extension) {
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("filosim-fuzz-" + std::to_string(::getpid()) + extension);
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace filosim::fuzz

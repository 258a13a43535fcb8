#pragma once
// A file that grows while the run goes (steps.csv, contacts.csv; docs/outputs.md): unlike the
// other outputs it lives under its final name from the start, so that it can be read during a
// long run. Text is added in blocks (a frame's rows), each with one write; a block that cannot
// be written whole (a full disk) is cut off again, so the file always ends with a complete
// block.
#include <filesystem>
#include <string_view>

namespace filosim {

class AppendFile {
 public:
  /// Creates `path` (and its parent folders), or empties it if it exists.
  explicit AppendFile(std::filesystem::path path);
  /// Continues `path` (a resumed run, docs/outputs.md): keeps its first `keep_bytes` bytes and
  /// cuts off the rest, what the run being resumed added after its checkpoint. Throws
  /// std::runtime_error naming the file when it is missing, shorter, or cannot be written.
  AppendFile(std::filesystem::path path, long long keep_bytes);
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  /// Adds `block` at the end. Throws std::runtime_error naming the file when it cannot be
  /// written; the file then ends where it ended before.
  void append(std::string_view block);
  /// Closes the file (later calls do nothing); throws std::runtime_error naming the file when
  /// closing fails.
  void close();
  bool is_open() const { return fd_ >= 0; }
  const std::filesystem::path& path() const { return path_; }
  /// Bytes of complete blocks: the file's length.
  long long size() const { return size_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  long long size_ = 0;  ///< bytes of complete blocks
};

}  // namespace filosim

#pragma once
// Every output file is written under a temporary name in its final folder and renamed when
// complete (docs/outputs.md), so an interrupted run never leaves a truncated file under its final
// name.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace filosim {

class AtomicFile {
 public:
  /// Creates the parent folders; nothing exists under `final_path` until commit().
  explicit AtomicFile(std::filesystem::path final_path);
  ~AtomicFile();  ///< removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Where to write (same folder as the final file, so the rename is atomic).
  const std::filesystem::path& temp_path() const { return temp_path_; }
  const std::filesystem::path& final_path() const { return final_path_; }
  /// Renames the temporary file to the final name (throws std::runtime_error on failure).
  void commit();

 private:
  std::filesystem::path final_path_;
  std::filesystem::path temp_path_;
  bool committed_ = false;
};

/// Writes a text or binary file atomically through a stream.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

}  // namespace filosim

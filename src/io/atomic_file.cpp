#include "io/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace filosim {
namespace {
std::atomic<unsigned> g_counter{0};

// Why the stream's last operation failed (a full disk, a file-size limit), as far as errno
// tells: a file stream sets no error code of its own.
std::string reason() { return errno != 0 ? std::string(": ") + std::strerror(errno) : ""; }
}  // namespace

AtomicFile::AtomicFile(std::filesystem::path final_path) : final_path_(std::move(final_path)) {
  if (final_path_.has_parent_path()) std::filesystem::create_directories(final_path_.parent_path());
  // Hidden, unique per process and file, and in the same folder as the final name.
  temp_path_ =
      final_path_.parent_path() / ("." + final_path_.filename().string() + ".tmp" +
                                   std::to_string(getpid()) + "-" + std::to_string(g_counter++));
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ignored;
    std::filesystem::remove(temp_path_, ignored);
  }
}

void AtomicFile::commit() {
  std::error_code ec;
  std::filesystem::rename(temp_path_, final_path_, ec);
  if (ec) {
    throw std::runtime_error("cannot write " + final_path_.string() + ": " + ec.message());
  }
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write) {
  AtomicFile file(path);
  {
    errno = 0;
    std::ofstream out(file.temp_path(), std::ios::binary);
    if (!out) throw std::runtime_error("cannot create " + file.temp_path().string() + reason());
    errno = 0;
    write(out);
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path.string() + reason());
  }
  file.commit();
}

}  // namespace filosim

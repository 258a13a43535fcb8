#include "io/append_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace filosim {
namespace {

[[noreturn]] void fail(const char* what, const std::filesystem::path& path, int error) {
  throw std::runtime_error(std::string(what) + " " + path.string() + ": " + std::strerror(error));
}

}  // namespace

AppendFile::AppendFile(std::filesystem::path path) : path_(std::move(path)) {
  if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path());
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) fail("cannot create", path_, errno);
}

AppendFile::AppendFile(std::filesystem::path path, long long keep_bytes)
    : path_(std::move(path)), size_(keep_bytes) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd_ < 0) fail("cannot open", path_, errno);
  const off_t end = ::lseek(fd_, 0, SEEK_END);
  if (end < 0) fail("cannot read the length of", path_, errno);
  if (end < keep_bytes) {
    throw std::runtime_error(path_.string() + " is shorter (" + std::to_string(end) +
                             " bytes) than when its run was saved (" + std::to_string(keep_bytes) +
                             " bytes)");
  }
  if (::ftruncate(fd_, keep_bytes) != 0) fail("cannot cut", path_, errno);
  if (::lseek(fd_, keep_bytes, SEEK_SET) < 0) fail("cannot seek in", path_, errno);
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

void AppendFile::append(std::string_view block) {
  if (fd_ < 0) throw std::logic_error("AppendFile::append after close: " + path_.string());
  const char* p = block.data();
  std::size_t left = block.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      // A block written in part (the disk filled up inside it) would leave a cut line: take it
      // back, and seek there, so the file ends with the last complete block.
      if (::ftruncate(fd_, size_) == 0) ::lseek(fd_, size_, SEEK_SET);
      fail("cannot write", path_, error);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  size_ += static_cast<long long>(block.size());
}

void AppendFile::close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("cannot write", path_, errno);
}

}  // namespace filosim

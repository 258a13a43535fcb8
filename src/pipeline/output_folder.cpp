#include "pipeline/output_folder.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/version.h"
#include "io/atomic_file.h"

namespace filosim {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const fs::path& out, const std::string& why) {
  throw InputError({out.string(), 0, 0, ""}, why);
}

// A folder that cannot be written is no bad input but an I/O failure (exit code 1); said
// before any work is done.
[[noreturn]] void cannot_write(const fs::path& out, const std::string& why) {
  throw std::runtime_error("cannot write the output folder " + out.string() + ": " + why);
}

// `folder`: `out` itself, or the folder that `out` would be created in.
void check_writable(const fs::path& out, const fs::path& folder) {
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    const std::string why = std::strerror(errno);
    cannot_write(out, folder == out ? why : folder.string() + ": " + why);
  }
}

}  // namespace

void check_output_folder(const fs::path& out, bool force, const char* report) {
  if (out.empty()) refuse(out, "the output folder's name is empty");
  if (!fs::exists(out)) {
    // create_directories would fail on a path through a file: say so now, as bad input.
    fs::path ancestor = fs::absolute(out).parent_path();
    while (!fs::exists(ancestor)) ancestor = ancestor.parent_path();
    if (!fs::is_directory(ancestor)) cannot_write(out, ancestor.string() + " is not a folder");
    check_writable(out, ancestor);
    return;
  }
  if (!fs::is_directory(out)) cannot_write(out, "it exists and is not a folder");
  check_writable(out, out);
  if (fs::is_empty(out) || fs::exists(out / report)) return;
  const bool filosims = fs::exists(out / kOutputFolderMarker);
  if (filosims && force) return;
  if (filosims) {
    refuse(out, std::string("the output folder holds a filosim output that did not finish (no ") +
                    report + "; the run was killed?): --force replaces it");
  }
  refuse(out, std::string("the output folder is not empty and was not written by filosim (no ") +
                  kOutputFolderMarker + ", no " + report + "): choose another folder or empty it" +
                  (force ? " (--force replaces only a folder that filosim wrote)" : ""));
}

void check_resumable_folder(const fs::path& out) {
  if (!fs::is_directory(out) || !fs::exists(out / kOutputFolderMarker)) {
    refuse(out, std::string("nothing to resume: the output folder is not a filosim output (no ") +
                    kOutputFolderMarker + ")");
  }
  check_writable(out, out);
}

void remove_temporaries(const fs::path& out) {
  std::vector<fs::path> temporaries;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.front() == '.' && name.find(".tmp") != std::string::npos)
      temporaries.push_back(entry.path());
  }
  for (const fs::path& p : temporaries) fs::remove(p);
}

void mark_output_folder(const fs::path& out) {
  fs::create_directories(out);
  write_file_atomically(out / kOutputFolderMarker, [](std::ostream& o) {
    o << "filosim " << version() << " output folder (docs/outputs.md)\n";
  });
}

void prepare_output_folder(const fs::path& out, bool force, const char* report) {
  check_output_folder(out, force, report);
  // The marker goes in before the earlier outputs are removed: at no moment is the folder
  // without a sign that filosim wrote it.
  mark_output_folder(out);
  std::vector<fs::path> earlier;
  for (const auto& entry : fs::directory_iterator(out)) {
    if (entry.path().filename() != kOutputFolderMarker) earlier.push_back(entry.path());
  }
  for (const fs::path& p : earlier) fs::remove_all(p);
}

}  // namespace filosim

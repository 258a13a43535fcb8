#include "pipeline/output_folder.h"

#include "common/error.h"

namespace filosim {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const fs::path& out, const std::string& why) {
  throw InputError({out.string(), 0, 0, ""}, why);
}

}  // namespace

void check_output_folder(const fs::path& out) {
  if (out.empty()) refuse(out, "the output folder's name is empty");
  if (!fs::exists(out)) {
    // create_directories would fail on a path through a file: say so now, as bad input.
    fs::path ancestor = fs::absolute(out).parent_path();
    while (!fs::exists(ancestor)) ancestor = ancestor.parent_path();
    if (!fs::is_directory(ancestor)) {
      refuse(out, "cannot create the output folder: " + ancestor.string() + " is not a folder");
    }
    return;
  }
  if (!fs::is_directory(out)) refuse(out, "the output path exists and is not a folder");
  if (fs::is_empty(out)) return;
  if (!fs::exists(out / "run.json")) {
    refuse(out,
           "the output folder is not empty and holds no earlier filosim run (no run.json): "
           "choose another folder or empty it");
  }
}

void prepare_output_folder(const fs::path& out) {
  check_output_folder(out);
  if (!fs::exists(out)) {
    fs::create_directories(out);
    return;
  }
  // Empty, or an earlier run: everything in it was written by filosim.
  for (const auto& entry : fs::directory_iterator(out)) fs::remove_all(entry.path());
}

}  // namespace filosim

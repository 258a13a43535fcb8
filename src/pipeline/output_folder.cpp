#include "pipeline/output_folder.h"

#include "common/error.h"

namespace filosim {

void prepare_output_folder(const std::filesystem::path& out) {
  namespace fs = std::filesystem;
  if (!fs::exists(out)) {
    fs::create_directories(out);
    return;
  }
  if (!fs::is_directory(out)) {
    throw InputError({out.string(), 0, 0, ""}, "the output path exists and is not a folder");
  }
  if (fs::is_empty(out)) return;
  if (!fs::exists(out / "run.json")) {
    throw InputError({out.string(), 0, 0, ""},
                     "the output folder is not empty and holds no earlier filosim run (no "
                     "run.json): choose another folder or empty it");
  }
  // An earlier run: everything in it was written by filosim.
  for (const auto& entry : fs::directory_iterator(out)) fs::remove_all(entry.path());
}

}  // namespace filosim

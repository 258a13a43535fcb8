#include "scene/loader.h"

#include <fstream>
#include <sstream>

#include "scene/internal/sections.h"
#include "scene/internal/toml_reader.h"

namespace filosim {
namespace {

using scene_internal::ReadContext;
using scene_internal::TableReader;

Scene read(std::string_view text, const std::string& display_name,
           const std::filesystem::path& base_dir, std::set<std::string>* known_keys) {
  DiagnosticList diagnostics;
  ReadContext context{display_name, &diagnostics, known_keys};
  toml::table document;
  try {
    document = toml::parse(text, display_name);
  } catch (const toml::parse_error& e) {
    const auto& begin = e.source().begin;
    throw InputError(
        {display_name, static_cast<int>(begin.line), static_cast<int>(begin.column), ""},
        "TOML syntax error: " + std::string(e.description()));
  }

  Scene scene;
  scene.info.name = std::filesystem::path(display_name).stem().string();
  TableReader root(&document, "", "", &context);
  if (const auto format = root.integer("format", true); format && *format != 1) {
    root.error("format",
               "this is scene format version 1; found version " + std::to_string(*format));
  }
  // Effects first: the other sections warn about keys that configure an effect that is off.
  read_effects(root, scene);
  read_scene_info(root, scene);
  read_solver(root, scene);
  read_medium(root, scene);
  read_materials(root, scene);
  read_cells(root, scene, base_dir);
  read_obstacles(root, scene, base_dir);
  read_texture(root, scene);
  read_microscope(root, scene, base_dir);
  bool images_given = false;
  read_output(root, scene, &images_given);
  root.finish();
  if (!diagnostics.has_errors()) cross_check(root, scene, images_given);
  diagnostics.throw_if_errors();
  scene.warnings = diagnostics.warnings();
  return scene;
}

}  // namespace

Scene load_scene(const std::filesystem::path& file) {
  // An ifstream opens a folder and reads nothing from it: say what it is.
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw InputError({file.string(), 0, 0, ""}, "is a directory, not a scene file");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError({file.string(), 0, 0, ""}, "cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  const std::filesystem::path absolute = std::filesystem::absolute(file);
  Scene scene = read(text.str(), file.string(), absolute.parent_path(), nullptr);
  scene.source_file = absolute.string();
  return scene;
}

Scene parse_scene(std::string_view text, const std::string& display_name,
                  const std::filesystem::path& base_dir) {
  return read(text, display_name, base_dir, nullptr);
}

std::set<std::string> known_keys_of(std::string_view text, const std::filesystem::path& base_dir) {
  std::set<std::string> keys;
  read(text, "keys.toml", base_dir, &keys);
  return keys;
}

}  // namespace filosim

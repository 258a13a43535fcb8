#pragma once
// Loading a scene file (docs/scene-format.md, version 1): every key, type, default, unit and
// dimension is checked, all problems are collected, and the scene comes back in internal units.
#include <filesystem>
#include <set>
#include <string>
#include <string_view>

#include "scene/scene.h"

namespace filosim {

/// Reads and validates a scene file. Throws InputError listing every problem found (file, line,
/// column, key path, expected and found). Warnings (effects configured but off, ...) are
/// returned in Scene::warnings.
Scene load_scene(const std::filesystem::path& file);

/// The same from text; `display_name` appears in messages and relative paths (meshes, PSF
/// files) are resolved against `base_dir`.
Scene parse_scene(std::string_view text, const std::string& display_name,
                  const std::filesystem::path& base_dir);

/// Every key path the loader knows, normalised ("cell[].body.radius", "materials.NAME.young"),
/// as recorded by parsing `text` (the documentation check feeds it a scene using every key).
std::set<std::string> known_keys_of(std::string_view text, const std::filesystem::path& base_dir);

}  // namespace filosim

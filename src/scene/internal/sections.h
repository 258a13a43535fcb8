#pragma once
// The readers of the scene's sections, one per table of docs/scene-format.md, and the checks
// between sections. Effects are read first: the other sections warn about keys that configure
// an effect which is off.
#include <filesystem>

#include "scene/internal/toml_reader.h"
#include "scene/scene.h"

namespace filosim::scene_internal {

void read_scene_info(TableReader& root, Scene& scene);
void read_effects(TableReader& root, Scene& scene);
void read_solver(TableReader& root, Scene& scene);
void read_medium(TableReader& root, Scene& scene);
void read_materials(TableReader& root, Scene& scene);
void read_cells(TableReader& root, Scene& scene, const std::filesystem::path& base_dir);
void read_obstacles(TableReader& root, Scene& scene, const std::filesystem::path& base_dir);
void read_texture(TableReader& root, Scene& scene);
void read_microscope(TableReader& root, Scene& scene, const std::filesystem::path& base_dir);
void read_output(TableReader& root, Scene& scene, bool* images_given);

/// A path from the scene, resolved against the scene's folder; an error when it is missing.
std::string resolve_file(TableReader& table, std::string_view key,
                         const std::filesystem::path& base_dir, bool required);

/// Checks that need several sections: references to materials, trajectories against
/// max_shift_per_step, cells inside the domain, effects configured but off, outputs that need
/// an effect or the microscope.
void cross_check(TableReader& root, Scene& scene, bool images_given);

}  // namespace filosim::scene_internal

#pragma once
// Running a scene: the stages its [effects] and [output] call for (stage_plan.h), frame by
// frame, into the output folder (docs/outputs.md).
#include <filesystem>
#include <optional>

#include "geometry/run_estimate.h"
#include "scene/scene.h"

namespace filosim {

struct RunOptions {
  std::filesystem::path output_folder;
  std::optional<int> threads;  ///< overrides solver.threads; 0 = all cores
  bool progress = false;       ///< draw a progress bar on stderr
  /// Replace the output folder also when it holds a filosim output that did not finish (a
  /// killed run): any folder with filosim's marker (docs/outputs.md), never another.
  bool force = false;
  /// Continue the stopped run in the output folder from its checkpoint (docs/outputs.md,
  /// "Checkpoints and --resume"); excludes `force`.
  bool resume = false;
};

/// Builds the geometry (input errors surface here, before anything is written), prepares the
/// output folder and runs every planned stage. Throws InputError for bad input (nothing is
/// written then), NumericalError or std::runtime_error for failures, Interrupted on Ctrl-C
/// (the files written so far are complete). With options.resume, the run continues from the
/// checkpoint in the output folder and the outputs are those of an uninterrupted run; an
/// InputError (before anything is built) when there is nothing to resume or the checkpoint
/// belongs to another scene or program.
void run_pipeline(const Scene& scene, const RunOptions& options);

/// `filosim compare`: runs the scene with both engines (solver.engine = "fem" and "rigid") into
/// output_folder/fem and output_folder/rigid, then writes output_folder/compare.md,
/// compare.json and the plots and previews of docs/outputs.md, "Comparing the engines".
/// Throws as run_pipeline does.
void compare_engines(const Scene& scene, const RunOptions& options);

/// What `filosim validate` adds to the loader's checks: the geometry is built (meshes read,
/// cells placed, filopodia fitted), so geometric errors are reported before a run. Returns
/// what the run will cost (docs/scene-format.md, "Risky scenes").
RunEstimate check_scene_geometry(const Scene& scene);

}  // namespace filosim

#pragma once
// Which stages a run builds (docs/architecture.md, data flow): exactly those that the scene's
// [effects] and [output] call for, in pipeline order. A stage that is not in the plan is never
// constructed; run.json's "stages" lists exactly the planned ones.
#include <string>
#include <vector>

#include "scene/scene.h"

namespace filosim {

/// Stage names (docs/outputs.md, run.json): geometry, mechanics.dynamics, mechanics.detection,
/// mechanics.response, texture, phantom, optics.blur, optics.illumination, optics.camera,
/// output.images, output.labels, output.meshes, output.phantom, output.contacts,
/// output.previews.
std::vector<std::string> plan_stages(const Scene& scene);

/// True if `name` is in the plan.
bool plans(const std::vector<std::string>& plan, const std::string& name);

/// Whether any filopodium will exist (generated or explicit, with effects.filopodia on).
bool scene_has_filopodia(const Scene& scene);

/// Whether cell and filopodium masks can be written (labels on and a voxel grid given).
bool scene_writes_masks(const Scene& scene);

}  // namespace filosim

#pragma once
// The resolved scene as TOML (`filosim validate`, OUT/scene.resolved.toml): every key written,
// defaults filled in, every quantity in internal units (µm, s, pN, Pa, mg, rad) with the
// shortest decimal that reads back exactly, so that loading the text gives an identical Scene.
#include <string>

#include "scene/scene.h"

namespace filosim {

std::string write_resolved_scene(const Scene& scene);

}  // namespace filosim

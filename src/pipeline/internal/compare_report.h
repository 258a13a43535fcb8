#pragma once
// compare.json and compare.md of `filosim compare` (docs/outputs.md, "Comparing the
// engines"): per engine the summary of its EngineRecorder and its run.json, the ratio
// fem/rigid, and the per-frame series.
#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/internal/engine_recorder.h"

namespace filosim::pipeline_internal {

struct EngineRun {
  std::string engine;  ///< "fem" or "rigid"
  const EngineRecorder* figures = nullptr;
  nlohmann::json run;  ///< its run.json
};

nlohmann::json compare_json(const Scene& scene, const EngineRun& fem, const EngineRun& rigid);
/// The page: a table of the summary, how each figure is measured, the plots and the preview.
std::string compare_markdown(const nlohmann::json& compare, int preview_frame);

}  // namespace filosim::pipeline_internal

#pragma once
// run.json (docs/outputs.md): the machine-readable facts of a run.
#include <nlohmann/json.hpp>

#include "pipeline/internal/run_context.h"
#include "sim/relaxation.h"
#include "sim/step_record.h"

namespace filosim::pipeline_internal {

/// version, scene (path, SHA-256), seed, threads, engine, provenance, effects.
nlohmann::json run_header(const RunContext& context, int threads);
/// mesh: per cell tets, nodes, surface triangles, quality; per filopodium nodes. Mechanics
/// figures (core nodes, floored nodes) are added by the caller.
nlohmann::json mesh_report(const Geometry& geometry);
/// stages: { name: { calls, seconds } } for every stage in the clock.
nlohmann::json stage_report(const StageClock& clock);
/// mechanics: the step totals.
nlohmann::json mechanics_report(const MechanicsTotals& totals);
/// relaxation: per component class (bodies, filopodia) the slowest mode's time constant and
/// damping ratio, and whether all are overdamped.
nlohmann::json relaxation_report(const Relaxation& relaxation);
/// mass_floor_scale and slowest_mode { time_constant_s, damping_ratio } of one component,
/// into its mesh entry.
void add_mode_report(nlohmann::json& entry, double floor_scale,
                     const std::optional<ModeDamping>& mode);
/// wall_seconds: `total_s` and the stages' seconds summed per phase (geometry, mechanics,
/// texture, optics, output).
nlohmann::json wall_seconds_report(const StageClock& clock, double total_s);

}  // namespace filosim::pipeline_internal

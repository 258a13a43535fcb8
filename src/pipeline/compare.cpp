// filosim compare: the same scene through both engines, then the comparison (docs/outputs.md,
// "Comparing the engines").
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/log.h"
#include "io/atomic_file.h"
#include "io/preview.h"
#include "pipeline/internal/compare_report.h"
#include "pipeline/internal/engine_recorder.h"
#include "pipeline/internal/line_plot.h"
#include "pipeline/internal/run_observer.h"
#include "pipeline/output_folder.h"
#include "pipeline/pipeline.h"
#include "pipeline/stage_plan.h"

namespace filosim {
namespace {

namespace fs = std::filesystem;
using namespace pipeline_internal;

constexpr std::array<std::uint8_t, 3> kFemColour{31, 119, 180}, kRigidColour{255, 127, 14};

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

void write_plot(const fs::path& file, const EngineRecorder& fem, const EngineRecorder& rigid,
                double FrameFigures::*value) {
  std::vector<PlotSeries> series;
  for (const auto& [rec, colour] : {std::pair{&fem, kFemColour}, std::pair{&rigid, kRigidColour}}) {
    PlotSeries s;
    s.colour = colour;
    for (const FrameFigures& f : rec->frames()) {
      s.x.push_back(f.frame);
      s.y.push_back(f.*value);
    }
    series.push_back(s);
  }
  write_png(file, line_plot(series));
}

// The two runs' cell masks of their last frame, seen along z, side by side.
void write_preview(const fs::path& file, const VolumeU16& fem, const VolumeU16& rigid) {
  std::vector<RgbImage> pictures;
  for (const VolumeU16* v : {&fem, &rigid}) {
    const std::vector<float> labels(v->values().begin(), v->values().end());
    const Plane p = label_projection(labels, v->dims(), v->voxel_size_um(), View::xy);
    pictures.push_back(square_pixels(coloured_labels(p), p.pixel_width_um, p.pixel_height_um));
  }
  write_png(file, side_by_side(pictures, 8));
}

}  // namespace

void compare_engines(const Scene& scene, const RunOptions& options) {
  const fs::path out = options.output_folder;
  // OUT may be missing, empty, or an earlier comparison (it has compare.json), or with --force
  // one that was stopped; never a folder with other things in it, so that a mistyped -o
  // deletes nothing.
  check_output_folder(out, options.force, "compare.json");
  for (const char* engine : {"fem", "rigid"}) check_output_folder(out / engine, options.force);
  mark_output_folder(out);

  // Both runs write cell masks when the scene has a voxel grid: the Jaccard index needs them.
  Scene base = scene;
  base.output.labels = true;
  std::unique_ptr<EngineRecorder> recorders[2];
  nlohmann::json runs[2];
  for (int e = 0; e < 2; ++e) {
    Scene s = base;
    s.solver.engine = e == 0 ? Engine::fem : Engine::rigid;
    const char* name = e == 0 ? "fem" : "rigid";
    log_info(std::string("compare: the ") + name + " run");
    RunOptions o = options;
    o.output_folder = out / name;
    recorders[e] = std::make_unique<EngineRecorder>(s, e == 0 ? nullptr : recorders[0].get());
    run_scene(s, o, recorders[e].get());
    runs[e] = read_json(o.output_folder / "run.json");
  }

  const nlohmann::json c = compare_json(scene, {"fem", recorders[0].get(), runs[0]},
                                        {"rigid", recorders[1].get(), runs[1]});
  write_file_atomically(out / "compare.json", [&](std::ostream& o) { o << c.dump(2) << '\n'; });
  write_plot(out / "penetration.png", *recorders[0], *recorders[1], &FrameFigures::penetration_um);
  write_plot(out / "time.png", *recorders[0], *recorders[1], &FrameFigures::wall_s);
  int preview_frame = -1;
  if (recorders[0]->last_mask() && recorders[1]->last_mask()) {
    preview_frame = recorders[1]->frames().back().frame;
    write_preview(out / ("preview_" + std::to_string(preview_frame) + ".png"),
                  *recorders[0]->last_mask(), *recorders[1]->last_mask());
  }
  write_file_atomically(out / "compare.md",
                        [&](std::ostream& o) { o << compare_markdown(c, preview_frame); });
}

}  // namespace filosim

// run_pipeline: the stages of a scene, frame by frame (ARCHITECTURE.md, data flow).
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "collision/contact_vtk.h"
#include "common/interrupt.h"
#include "common/log.h"
#include "common/progress.h"
#include "geometry/build_geometry.h"
#include "io/atomic_file.h"
#include "pipeline/internal/image_sink.h"
#include "pipeline/internal/label_sink.h"
#include "pipeline/internal/mechanics_log.h"
#include "pipeline/internal/mesh_sink.h"
#include "pipeline/internal/previews.h"
#include "pipeline/internal/run_report.h"
#include "pipeline/output_folder.h"
#include "pipeline/pipeline.h"
#include "pipeline/stage_plan.h"
#include "scene/writer.h"
#include "sim/simulation.h"

namespace filosim {
namespace {

using namespace pipeline_internal;

// The stages of one run, built from the plan: a stage that is not planned is never made.
class Run {
 public:
  Run(const Scene& scene, const RunOptions& options, int threads);
  void execute();

 private:
  void advance_to(int frame);
  Frame frame(int index) const;
  void consume(const Frame& frame);
  void finish();
  nlohmann::json report(bool complete, int frames_done);
  void write_report(bool complete, int frames_done);

  const Scene& scene_;
  const RunOptions& options_;
  int threads_;
  std::vector<std::string> plan_;
  StageClock clock_;
  Stopwatch total_;
  Geometry geometry_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<RunContext> context_;
  std::unique_ptr<MechanicsLog> log_;
  std::unique_ptr<LabelSink> labels_;
  std::unique_ptr<ImageSink> images_;
  std::unique_ptr<MeshSink> meshes_;
  std::unique_ptr<Progress> progress_;
};

Run::Run(const Scene& scene, const RunOptions& options, int threads)
    : scene_(scene), options_(options), threads_(threads), plan_(plan_stages(scene)) {
  for (const auto& s : plan_) clock_.declare(s);
  {
    ScopedStage stage(clock_, "geometry");
    geometry_ = build_geometry(scene);
  }
  if (scene.effects.mechanics) sim_ = std::make_unique<Simulation>(scene, geometry_);
  // Everything that can reject the input has run: only now is anything written.
  prepare_output_folder(options.output_folder);
  context_ =
      std::make_unique<RunContext>(RunContext{scene, geometry_, options.output_folder, clock_});
  write_file_atomically(options.output_folder / "scene.resolved.toml",
                        [&](std::ostream& o) { o << write_resolved_scene(scene); });
  if (sim_) log_ = std::make_unique<MechanicsLog>(*context_, scene.effects.collisions.any());
  if (plans(plan_, "output.labels")) labels_ = std::make_unique<LabelSink>(*context_);
  if (plans(plan_, "texture")) images_ = std::make_unique<ImageSink>(*context_);
  if (plans(plan_, "output.meshes")) meshes_ = std::make_unique<MeshSink>(*context_);
  progress_ = std::make_unique<Progress>("filosim", scene.info.frames, options.progress);
}

void Run::advance_to(int index) {
  if (!sim_ || index == 0) return;
  const long steps = total_steps(scene_);
  for (int s = 0; s < scene_.info.steps_per_frame; ++s) {
    check_interrupt();
    const StepRecord& r = sim_->step();
    log_->step(r);
    progress_->update(index - 1, "step " + std::to_string(r.step) + "/" + std::to_string(steps));
  }
  log_->frame_contacts(index, sim_->contact_pairs());
  if (plans(plan_, "output.contacts")) {
    ScopedStage stage(clock_, "output.contacts");
    AtomicFile file(options_.output_folder / "meshes" /
                    ("contacts_" + context_->frame_number(index) + ".vtk"));
    write_contacts_vtk(file.temp_path().string(), sim_->last_contacts());
    file.commit();
  }
}

Frame Run::frame(int index) const {
  Frame f = sim_ ? sim_->frame(index) : rest_frame(geometry_);
  f.index = index;
  return f;
}

void Run::consume(const Frame& f) {
  if (labels_) labels_->consume(f);
  if (images_) images_->consume(f, labels_ ? labels_->last_cell_mask() : nullptr);
  if (meshes_) {
    std::vector<std::vector<Eigen::Index>> driven;
    std::vector<VecX> stress;
    if (sim_) {
      for (int c = 0; c < static_cast<int>(geometry_.cells.size()); ++c) {
        driven.push_back(sim_->core_nodes(c));
        stress.push_back(sim_->von_mises_stress(c));
      }
    }
    meshes_->consume(f, driven, stress);
  }
}

void Run::execute() {
  int done = 0;
  try {
    for (int k = 0; k < scene_.info.frames; ++k) {
      check_interrupt();
      advance_to(k);
      consume(frame(k));
      done = k + 1;
      progress_->update(done);
    }
    finish();
  } catch (const Interrupted&) {
    progress_->finish();
    write_report(false, done);
    throw;
  }
  progress_->finish();
  write_report(true, done);
}

void Run::finish() {
  if (log_) log_->finish();
  if (labels_) labels_->finish();
  if (meshes_) meshes_->finish();
  if (plans(plan_, "output.previews")) {
    write_previews(*context_, images_ ? images_->kept_frames() : std::map<int, VolumeU16>{},
                   labels_ ? labels_->kept_masks() : std::map<int, LabelMasks>{});
  }
}

nlohmann::json Run::report(bool complete, int frames_done) {
  if (images_) images_->report_stages();
  if (sim_) {
    const long steps = sim_->totals().steps;
    for (const char* stage : {"mechanics.dynamics", "mechanics.detection", "mechanics.response"}) {
      if (plans(plan_, stage)) clock_.set(stage, steps, sim_->seconds(stage));
    }
  }
  nlohmann::json r = run_header(*context_, threads_);
  r["complete"] = complete;
  r["frames_written"] = frames_done;
  r["stages"] = stage_report(clock_);
  nlohmann::json mesh = mesh_report(geometry_);
  if (sim_) {
    for (std::size_t c = 0; c < geometry_.cells.size(); ++c) {
      mesh["cells"][c]["core_nodes"] = sim_->core_nodes(static_cast<int>(c)).size();
      mesh["cells"][c]["mass_floored_nodes"] = sim_->mass_floored_nodes(static_cast<int>(c));
    }
    for (std::size_t f = 0; f < geometry_.filopodia.size(); ++f) {
      mesh["filopodia"][f]["mass_floored_nodes"] =
          sim_->mass_floored_nodes_of_filopodium(static_cast<int>(f));
    }
    const MechanicsTotals& t = sim_->totals();
    r["mechanics"] = {{"steps", t.steps},
                      {"contacts_total", t.contacts_total},
                      {"max_penetration_um", t.max_penetration_um},
                      {"max_attachment_error_um", t.max_attachment_error_um},
                      {"pgs_iterations_mean", t.pgs_iterations_mean()},
                      {"pgs_iterations_max", t.pgs_iterations_max},
                      {"steps_at_max_iterations", t.steps_at_max_iterations},
                      {"infeasible_steps", t.infeasible_steps},
                      {"epa_contacts", t.epa_contacts}};
  }
  r["mesh"] = mesh;
  nlohmann::json images = images_ ? images_->images_report() : nlohmann::json::object();
  if (labels_) images["mask_tie_voxels"] = labels_->tie_voxels();
  if (images_) r["texture"] = images_->texture_report();
  if (!images.empty()) r["images"] = images;
  double phases[5] = {0, 0, 0, 0, 0};  // geometry, mechanics, texture, optics, output
  for (const auto& [name, s] : clock_.stats()) {
    const int phase = name == "geometry"                       ? 0
                      : name.rfind("mechanics", 0) == 0        ? 1
                      : name == "texture" || name == "phantom" ? 2
                      : name.rfind("optics", 0) == 0           ? 3
                                                               : 4;
    // Finer splits ("optics.camera.integration") are already inside their parent stage.
    if (std::count(name.begin(), name.end(), '.') <= 1) phases[phase] += s.seconds;
  }
  r["wall_seconds"] = {{"total", total_.seconds()}, {"geometry", phases[0]},
                       {"mechanics", phases[1]},    {"texture", phases[2]},
                       {"optics", phases[3]},       {"output", phases[4]}};
  return r;
}

void Run::write_report(bool complete, int frames_done) {
  const nlohmann::json r = report(complete, frames_done);
  write_file_atomically(options_.output_folder / "run.json",
                        [&](std::ostream& o) { o << r.dump(2) << '\n'; });
}

}  // namespace

void run_pipeline(const Scene& scene, const RunOptions& options) {
  const int requested = options.threads.value_or(scene.solver.threads);
  const int threads = requested > 0 ? requested : tbb::info::default_concurrency();
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism,
                                  static_cast<std::size_t>(threads));
  Run run(scene, options, threads);
  run.execute();
}

void check_scene_geometry(const Scene& scene) { build_geometry(scene); }

}  // namespace filosim

// run_pipeline: the stages of a scene, frame by frame (docs/architecture.md, data flow).
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>

#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <utility>

#include "collision/contact_vtk.h"
#include "collision/start_clearance.h"
#include "common/error.h"
#include "common/interrupt.h"
#include "common/log.h"
#include "common/progress.h"
#include "common/state_archive.h"
#include "geometry/build_geometry.h"
#include "io/atomic_file.h"
#include "pipeline/internal/checkpoint.h"
#include "pipeline/internal/image_sink.h"
#include "pipeline/internal/label_sink.h"
#include "pipeline/internal/mechanics_engine.h"
#include "pipeline/internal/mechanics_log.h"
#include "pipeline/internal/mesh_sink.h"
#include "pipeline/internal/previews.h"
#include "pipeline/internal/run_observer.h"
#include "pipeline/internal/run_report.h"
#include "pipeline/output_folder.h"
#include "pipeline/pipeline.h"
#include "pipeline/stage_plan.h"
#include "scene/writer.h"
#include "sim/simulation.h"

namespace filosim {
namespace {

using namespace pipeline_internal;

// The checkpoint that options.output_folder holds for a run of `scene` (docs/outputs.md,
// "Checkpoints and --resume"); InputError, saying why, when there is nothing to resume.
Checkpoint resumable_checkpoint(const Scene& scene, const RunOptions& options) {
  const std::filesystem::path& out = options.output_folder;
  const auto refuse = [&](const std::string& why) {
    throw InputError({out.string(), 0, 0, ""}, why);
  };
  if (options.force) {
    refuse(
        "--resume and --force exclude each other: --resume continues the run in the folder, "
        "--force replaces it");
  }
  if (scene.solver.engine == Engine::rigid) {
    refuse(
        "--resume is not available with solver.engine = \"rigid\": Bullet's solver keeps "
        "state (contact manifolds, warm-started constraints) that cannot be saved, so a "
        "resumed run would differ from an uninterrupted one");
  }
  check_resumable_folder(out);
  if (std::filesystem::exists(out / "run.json")) {
    std::ifstream in(out / "run.json");
    const nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
    if (!report.is_discarded() && report.value("complete", false)) {
      refuse("nothing to resume: the run in the folder finished (run.json says complete)");
    }
  }
  std::optional<Checkpoint> checkpoint = read_checkpoint(out);
  if (!checkpoint) {
    refuse(
        "nothing to resume: the folder holds no checkpoint (the run stopped before its first "
        "frame was written); --force starts it anew");
  }
  check_same_run(*checkpoint, RunIdentity::of(scene), scene, out);
  return std::move(*checkpoint);
}

// The stages of one run, built from the plan: a stage that is not planned is never made.
class Run {
 public:
  /// `resume`: the checkpoint to continue from (null: a new run).
  Run(const Scene& scene, const RunOptions& options, int threads, RunObserver* observer,
      const Checkpoint* resume);
  void execute();

 private:
  void restore(const Checkpoint& checkpoint);
  void save_checkpoint(int frame);
  void advance_to(int frame);
  Frame frame(int index) const;
  void consume(const Frame& frame);
  void close_files();
  void abandon(int frames_done, bool files_closed, const nlohmann::json& why);
  nlohmann::json report(bool complete, int frames_done);
  void write_report(bool complete, int frames_done, const nlohmann::json& why);

  const Scene& scene_;
  const RunOptions& options_;
  int threads_;
  RunObserver* observer_;
  std::vector<std::string> plan_;
  StageClock clock_;
  Stopwatch total_;
  Geometry geometry_;
  std::unique_ptr<MechanicsEngine> sim_;
  std::unique_ptr<RunContext> context_;
  std::unique_ptr<MechanicsLog> log_;
  std::unique_ptr<LabelSink> labels_;
  std::unique_ptr<ImageSink> images_;
  std::unique_ptr<MeshSink> meshes_;
  std::unique_ptr<Progress> progress_;
  RunIdentity identity_;
  int first_frame_ = 0;  // after a resume: the frame after the checkpoint's
};

Run::Run(const Scene& scene, const RunOptions& options, int threads, RunObserver* observer,
         const Checkpoint* resume)
    : scene_(scene),
      options_(options),
      threads_(threads),
      observer_(observer),
      plan_(plan_stages(scene)) {
  for (const auto& s : plan_) clock_.declare(s);
  {
    ScopedStage stage(clock_, "geometry");
    geometry_ = build_geometry(scene);
    check_obstacle_clearance(scene, geometry_);
  }
  if (observer_) observer_->start(geometry_);
  if (scene.effects.mechanics) {
    sim_ = make_mechanics_engine(scene, geometry_);
  }
  context_ =
      std::make_unique<RunContext>(RunContext{scene, geometry_, options.output_folder, clock_});
  // The sinks write nothing when made, but can still reject the input (a PSF file that is no
  // TIFF): they are made before the output folder is touched.
  if (plans(plan_, "output.labels")) labels_ = std::make_unique<LabelSink>(*context_);
  if (plans(plan_, "texture")) images_ = std::make_unique<ImageSink>(*context_);
  if (plans(plan_, "output.meshes")) meshes_ = std::make_unique<MeshSink>(*context_);
  // Ctrl-C while the geometry was built: stop before anything is written.
  check_interrupt();
  // Everything that can reject the input has run: only now is anything written.
  if (resume) {
    remove_temporaries(options.output_folder);
    restore(*resume);
  } else {
    prepare_output_folder(options.output_folder, options.force);
    write_file_atomically(options.output_folder / "scene.resolved.toml",
                          [&](std::ostream& o) { o << write_resolved_scene(scene); });
    if (sim_) log_ = std::make_unique<MechanicsLog>(*context_, scene.effects.collisions.any());
  }
  progress_ = std::make_unique<Progress>("filosim", scene.info.frames, options.progress);
  identity_ = resume ? resume->identity : RunIdentity::of(scene);
}

// The run state, in the order save_checkpoint writes it: the logs' lengths first, as the log
// is opened with them.
void Run::restore(const Checkpoint& checkpoint) {
  StateReader in(checkpoint.state);
  MechanicsLog::Lengths lengths;
  in(lengths.steps)(lengths.contacts)(clock_);
  if (sim_) {
    log_ = std::make_unique<MechanicsLog>(*context_, scene_.effects.collisions.any(), lengths);
    sim_->resumable()->restore_run_state(in);
  }
  if (labels_) labels_->restore_run_state(in);
  if (images_) images_->restore_run_state(in);
  if (meshes_) meshes_->restore_run_state(in);
  if (!in.at_end()) {
    throw InputError({checkpoint_file(options_.output_folder).string(), 0, 0, ""},
                     "the checkpoint holds more than this scene's run state");
  }
  first_frame_ = checkpoint.frame + 1;
}

// After every frame (docs/outputs.md, "Checkpoints and --resume"); a run whose engine cannot be
// resumed exactly (rigid) writes none.
void Run::save_checkpoint(int frame) {
  if (sim_ && !sim_->resumable()) return;
  StateWriter out;
  const MechanicsLog::Lengths lengths = log_ ? log_->lengths() : MechanicsLog::Lengths{};
  out(lengths.steps)(lengths.contacts)(clock_);
  if (sim_) sim_->resumable()->save_run_state(out);
  if (labels_) labels_->save_run_state(out);
  if (images_) images_->save_run_state(out);
  if (meshes_) meshes_->save_run_state(out);
  write_checkpoint(options_.output_folder, {identity_, frame, out.bytes()});
}

void Run::advance_to(int index) {
  if (!sim_ || index == 0) return;
  const long steps = total_steps(scene_);
  for (int s = 0; s < scene_.info.steps_per_frame; ++s) {
    check_interrupt();
    const StepRecord& r = sim_->step();
    log_->step(r);
    if (observer_) observer_->step(r);
    progress_->update(index - 1, "step " + std::to_string(r.step) + "/" + std::to_string(steps));
  }
  log_->frame_contacts(index, sim_->contact_pairs());
  log_->flush();
  if (plans(plan_, "output.contacts")) {
    ScopedStage stage(clock_, "output.contacts");
    write_file_atomically(
        options_.output_folder / "meshes" / ("contacts_" + context_->frame_number(index) + ".vtk"),
        [&](std::ostream& o) { write_contacts_vtk(o, sim_->last_contacts()); });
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
  if (observer_) observer_->frame(f, labels_ ? labels_->last_cell_mask() : nullptr);
}

void Run::execute() {
  int done = first_frame_;
  bool files_closed = false;
  try {
    for (int k = first_frame_; k < scene_.info.frames; ++k) {
      check_interrupt();
      advance_to(k);
      consume(frame(k));
      save_checkpoint(k);
      done = k + 1;
      progress_->update(done);
    }
    close_files();
    files_closed = true;
    if (plans(plan_, "output.previews")) {
      write_previews(*context_, images_ ? images_->kept_frames() : std::map<int, VolumeU16>{},
                     labels_ ? labels_->kept_masks() : std::map<int, LabelMasks>{});
    }
  } catch (const Interrupted& i) {
    abandon(done, files_closed, {{"interrupted_by", i.signal_name()}});
    throw;
  } catch (const std::exception& e) {
    abandon(done, files_closed, {{"error", e.what()}});
    throw;
  }
  progress_->finish();
  write_report(true, done, nlohmann::json::object());
  // A finished run needs no checkpoint: run.json says it is complete.
  std::filesystem::remove_all(options_.output_folder / "checkpoint");
}

// The files that cover the whole run (steps.csv and contacts.csv, which grow frame by frame,
// man_track.txt, filopodia.json, tracks.csv, cells.pvd); each sink's finish may be called again.
void Run::close_files() {
  if (log_) log_->finish();
  if (labels_) labels_->finish();
  if (meshes_) meshes_->finish();
}

// A run that stops early (Ctrl-C, SIGTERM, a failure) still leaves a consistent folder: the
// per-run files cover the frames written, and run.json says the run is incomplete and why (`why`:
// its keys are added to run.json). Nothing here may replace the exception that stopped the run.
void Run::abandon(int frames_done, bool files_closed, const nlohmann::json& why) {
  progress_->finish();
  if (!files_closed) {
    // Each file on its own: one that cannot be written (a full disk) does not keep the others
    // from recording the frames written.
    const auto close = [](auto& sink) {
      if (!sink) return;
      try {
        sink->finish();
      } catch (const std::exception& e) {
        log_error(std::string("while closing the files of a stopped run: ") + e.what());
      }
    };
    close(log_);
    close(labels_);
    close(meshes_);
  }
  try {
    write_report(false, frames_done, why);
  } catch (const std::exception& e) {
    log_error(std::string("cannot write run.json: ") + e.what());
  }
}

nlohmann::json Run::report(bool complete, int frames_done) {
  if (images_) images_->report_stages();
  if (sim_) {
    const MechanicsTotals& t = sim_->totals();
    const std::pair<const char*, double> stages[] = {{"mechanics.dynamics", t.seconds_dynamics},
                                                     {"mechanics.detection", t.seconds_detection},
                                                     {"mechanics.response", t.seconds_response}};
    for (const auto& [stage, seconds] : stages) {
      if (plans(plan_, stage)) clock_.set(stage, t.steps, seconds);
    }
  }
  nlohmann::json r = run_header(*context_, threads_);
  r["complete"] = complete;
  r["frames_written"] = frames_done;
  r["stages"] = stage_report(clock_);
  nlohmann::json mesh = mesh_report(geometry_);
  if (sim_) {
    r["mechanics"] = mechanics_report(sim_->totals());
    sim_->add_report(r, mesh);
  }
  r["mesh"] = mesh;
  nlohmann::json images = images_ ? images_->images_report() : nlohmann::json::object();
  if (labels_ && scene_writes_masks(scene_)) images["mask_tie_voxels"] = labels_->tie_voxels();
  if (images_) r["texture"] = images_->texture_report();
  if (!images.empty()) r["images"] = images;
  r["wall_seconds"] = wall_seconds_report(clock_, total_.seconds());
  return r;
}

void Run::write_report(bool complete, int frames_done, const nlohmann::json& why) {
  nlohmann::json r = report(complete, frames_done);
  r.update(why);
  write_file_atomically(options_.output_folder / "run.json",
                        [&](std::ostream& o) { o << r.dump(2) << '\n'; });
}

}  // namespace

void run_pipeline(const Scene& scene, const RunOptions& options) {
  pipeline_internal::run_scene(scene, options, nullptr);
}

void pipeline_internal::run_scene(const Scene& scene, const RunOptions& options,
                                  RunObserver* observer) {
  // A bad -o, or nothing to resume, is bad input: said now, not after the geometry is built.
  std::optional<Checkpoint> checkpoint;
  if (options.resume) {
    checkpoint = resumable_checkpoint(scene, options);
  } else {
    check_output_folder(options.output_folder, options.force);
  }
  const int requested = options.threads.value_or(scene.solver.threads);
  const int threads = requested > 0 ? requested : tbb::info::default_concurrency();
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism,
                                  static_cast<std::size_t>(threads));
  Run run(scene, options, threads, observer, checkpoint ? &*checkpoint : nullptr);
  run.execute();
}

RunEstimate check_scene_geometry(const Scene& scene) {
  const Geometry geometry = build_geometry(scene);
  check_obstacle_clearance(scene, geometry);
  return estimate_run(scene, geometry);
}

}  // namespace filosim

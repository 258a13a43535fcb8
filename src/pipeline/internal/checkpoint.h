#pragma once
// A run's checkpoint (docs/outputs.md, "Checkpoints and --resume"): OUT/checkpoint/state.bin,
// rewritten atomically after every frame, holds what a resumed run needs to continue bit for
// bit after that frame, and what identifies the run it belongs to.
//
// Layout: the magic "FSIMCKPT", the format version (uint32) and 0x01020304 (uint32, the byte
// order), then as common/state_archive.h stores them the program version, the SHA-256 of the
// scene file's bytes, the SHA-256 of the resolved scene text, the frame (int32) and the run
// state, and last the SHA-256 (64 hex digits) of everything before it.
#include <filesystem>
#include <optional>
#include <string>

#include "scene/scene.h"

namespace filosim::pipeline_internal {

/// What a checkpoint must match to be resumed: the same program and the same scene.
struct RunIdentity {
  std::string program_version;
  std::string scene_file_sha256;      ///< "" for a scene not read from a file
  std::string resolved_scene_sha256;  ///< of write_resolved_scene(scene)

  /// The identity of a run of `scene` by this program (reads the scene file).
  static RunIdentity of(const Scene& scene);
};

struct Checkpoint {
  RunIdentity identity;
  int frame = -1;     ///< the last frame whose files were all written
  std::string state;  ///< the run state, as a StateWriter wrote it
};

/// OUT/checkpoint/state.bin.
std::filesystem::path checkpoint_file(const std::filesystem::path& out);

/// Replaces the checkpoint atomically (io/atomic_file.h).
void write_checkpoint(const std::filesystem::path& out, const Checkpoint& checkpoint);

/// The checkpoint in `out`; nothing if there is none. Throws InputError naming the file when it
/// is not a checkpoint of this format or is damaged (its checksum differs).
std::optional<Checkpoint> read_checkpoint(const std::filesystem::path& out);

/// Throws InputError, naming what changed, unless `checkpoint` belongs to a run of `scene` by
/// this program (`now`: RunIdentity::of(scene)).
void check_same_run(const Checkpoint& checkpoint, const RunIdentity& now, const Scene& scene,
                    const std::filesystem::path& out);

}  // namespace filosim::pipeline_internal

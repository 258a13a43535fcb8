#include "pipeline/internal/checkpoint.h"

#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/error.h"
#include "common/state_archive.h"
#include "common/version.h"
#include "io/atomic_file.h"
#include "io/sha256.h"
#include "scene/writer.h"

namespace filosim::pipeline_internal {
namespace {

namespace fs = std::filesystem;

constexpr char kMagic[8] = {'F', 'S', 'I', 'M', 'C', 'K', 'P', 'T'};
constexpr std::uint32_t kFormat = 1;
constexpr std::uint32_t kByteOrder = 0x01020304;
constexpr std::size_t kChecksumSize = 64;  // hex digits of a SHA-256

[[noreturn]] void refuse(const fs::path& file, const std::string& why) {
  throw InputError({file.string(), 0, 0, ""}, why);
}

template <class Archive>
void persist_header(Archive& archive, RunIdentity& id, int& frame) {
  archive(id.program_version)(id.scene_file_sha256)(id.resolved_scene_sha256)(frame);
}

}  // namespace

RunIdentity RunIdentity::of(const Scene& scene) {
  return {std::string(version()),
          scene.source_file.empty() ? std::string() : sha256_of_file(scene.source_file),
          sha256_of(write_resolved_scene(scene))};
}

fs::path checkpoint_file(const fs::path& out) { return out / "checkpoint" / "state.bin"; }

void write_checkpoint(const fs::path& out, const Checkpoint& checkpoint) {
  StateWriter w;
  w.raw(kMagic, sizeof kMagic);
  w(kFormat)(kByteOrder);
  RunIdentity id = checkpoint.identity;
  int frame = checkpoint.frame;
  persist_header(w, id, frame);
  w(checkpoint.state);
  const std::string sum = sha256_of(w.bytes());
  write_file_atomically(checkpoint_file(out), [&](std::ostream& o) {
    o.write(w.bytes().data(), static_cast<std::streamsize>(w.bytes().size()));
    o << sum;
  });
}

std::optional<Checkpoint> read_checkpoint(const fs::path& out) {
  const fs::path file = checkpoint_file(out);
  if (!fs::exists(file)) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in) throw std::runtime_error("cannot read " + file.string());
  const std::string all = bytes.str();
  const std::string_view text(all);
  if (text.size() < sizeof kMagic + kChecksumSize ||
      text.substr(0, sizeof kMagic) != std::string_view(kMagic, sizeof kMagic)) {
    refuse(file, "not a filosim checkpoint");
  }
  const std::string_view body = text.substr(0, text.size() - kChecksumSize);
  if (sha256_of(std::string(body)) != text.substr(body.size())) {
    refuse(file,
           "the checkpoint is damaged (its checksum does not match): cannot resume; "
           "--force starts the run anew");
  }
  StateReader r(body.substr(sizeof kMagic));
  std::uint32_t format = 0, order = 0;
  r(format)(order);
  if (format != kFormat || order != kByteOrder) {
    refuse(file, "the checkpoint has format " + std::to_string(format) +
                     (order != kByteOrder ? " in another byte order" : "") +
                     "; this filosim reads format " + std::to_string(kFormat));
  }
  Checkpoint c;
  persist_header(r, c.identity, c.frame);
  r(c.state);
  if (!r.at_end()) refuse(file, "the checkpoint has bytes after its end");
  return c;
}

void check_same_run(const Checkpoint& c, const RunIdentity& now, const Scene& scene,
                    const fs::path& out) {
  const fs::path file = checkpoint_file(out);
  if (c.identity.program_version != now.program_version) {
    refuse(file, "the run in " + out.string() + " was made by filosim " +
                     c.identity.program_version + ", this is filosim " + now.program_version +
                     ": a resumed run must use the same program (--force starts it anew)");
  }
  if (c.identity.scene_file_sha256 != now.scene_file_sha256) {
    refuse(scene.source_file, "the scene file " + scene.source_file + " changed since the run in " +
                                  out.string() +
                                  " began (its SHA-256 differs): cannot resume with another "
                                  "scene (--force starts the run anew)");
  }
  if (c.identity.resolved_scene_sha256 != now.resolved_scene_sha256) {
    refuse(scene.source_file, "the resolved scene of " + scene.source_file +
                                  " differs from that of the run in " + out.string() +
                                  " (an option such as --engine differs): cannot resume "
                                  "(--force starts the run anew)");
  }
}

}  // namespace filosim::pipeline_internal

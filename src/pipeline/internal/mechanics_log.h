#pragma once
// steps.csv (one row per mechanical step) and contacts.csv (per frame, the pairs of components
// in contact), docs/outputs.md. Both grow as the run goes: each frame's rows are added in one
// block once the frame's steps are done, so the files can be read during a run and end with a
// complete frame after a kill.
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "io/append_file.h"
#include "pipeline/internal/run_context.h"
#include "sim/step_record.h"

namespace filosim::pipeline_internal {

class MechanicsLog {
 public:
  /// The files' lengths after the last flush: where a resumed run continues them.
  struct Lengths {
    long long steps = 0, contacts = 0;
  };

  /// Creates steps.csv (and contacts.csv when `contacts`) with their header lines; or, for a
  /// resumed run, continues them at `resume` (docs/outputs.md, "Checkpoints and --resume"),
  /// cutting off what the stopped run wrote after its checkpoint.
  MechanicsLog(const RunContext& context, bool contacts,
               const std::optional<Lengths>& resume = std::nullopt);
  void step(const StepRecord& r);
  void frame_contacts(int frame, const std::vector<PairContacts>& pairs);
  /// Appends the rows recorded since the last flush to the files.
  void flush();
  /// Flushes and closes both files (once; later calls do nothing). After a flush that failed
  /// (a full disk) it only closes them: the rows that did not fit are not tried again.
  void finish();
  Lengths lengths() const;

 private:
  std::unique_ptr<AppendFile> steps_file_, contacts_file_;
  std::ostringstream steps_, contacts_;
  bool flush_failed_ = false;
};

}  // namespace filosim::pipeline_internal

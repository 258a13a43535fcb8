#pragma once
// steps.csv (one row per mechanical step) and contacts.csv (per frame, the pairs of components
// in contact), docs/outputs.md. Rows are streamed to temporary files and renamed at the end.
#include <fstream>
#include <memory>
#include <vector>

#include "io/atomic_file.h"
#include "pipeline/internal/run_context.h"
#include "sim/step_record.h"

namespace filosim::pipeline_internal {

class MechanicsLog {
 public:
  MechanicsLog(const RunContext& context, bool contacts);
  void step(const StepRecord& r);
  void frame_contacts(int frame, const std::vector<PairContacts>& pairs);
  /// Closes and renames both files (once; later calls do nothing).
  void finish();

 private:
  std::unique_ptr<AtomicFile> steps_file_, contacts_file_;
  std::ofstream steps_, contacts_;
};

}  // namespace filosim::pipeline_internal

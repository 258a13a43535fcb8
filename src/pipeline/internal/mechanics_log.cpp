#include "pipeline/internal/mechanics_log.h"

namespace filosim::pipeline_internal {
namespace {

// Appends what `rows` holds to `file` and empties it.
void drain(std::ostringstream& rows, AppendFile& file) {
  file.append(rows.view());
  rows.str({});
}

// Creates `name` in the output folder, or continues it at `length` on resume.
std::unique_ptr<AppendFile> open(const RunContext& c, const char* name,
                                 const std::optional<long long>& length) {
  if (length) return std::make_unique<AppendFile>(c.out / name, *length);
  return std::make_unique<AppendFile>(c.out / name);
}

}  // namespace

MechanicsLog::MechanicsLog(const RunContext& c, bool contacts,
                           const std::optional<Lengths>& resume) {
  using Length = std::optional<long long>;
  steps_file_ = open(c, "steps.csv", resume ? Length(resume->steps) : std::nullopt);
  steps_.precision(9);
  // A resumed run's files have their headers already.
  if (!resume) {
    steps_ << "step,frame,time_s,contacts,equality_rows,pgs_iterations,pgs_residual,"
              "max_penetration_um,max_attachment_error_um,total_normal_force_pN,kinetic_energy,"
              "elastic_energy,ms_dynamics,ms_detection,ms_response\n";
  }
  if (contacts) {
    contacts_file_ = open(c, "contacts.csv", resume ? Length(resume->contacts) : std::nullopt);
    contacts_.precision(9);
    if (!resume) contacts_ << "frame,class,a,b,rows,total_force_pN,min_gap_um\n";
  }
  flush();
}

MechanicsLog::Lengths MechanicsLog::lengths() const {
  return {steps_file_->size(), contacts_file_ ? contacts_file_->size() : 0};
}

void MechanicsLog::step(const StepRecord& r) {
  steps_ << r.step << ',' << r.frame << ',' << r.time_s << ',' << r.contact_rows << ','
         << r.equality_rows << ',' << r.pgs_iterations << ',' << r.pgs_residual_um << ','
         << r.max_penetration_um << ',' << r.max_attachment_error_um << ','
         << r.total_normal_force_pn << ',' << r.kinetic_energy << ',' << r.elastic_energy << ','
         << r.ms_dynamics << ',' << r.ms_detection << ',' << r.ms_response << '\n';
}

void MechanicsLog::frame_contacts(int frame, const std::vector<PairContacts>& pairs) {
  if (!contacts_file_) return;
  for (const PairContacts& p : pairs) {
    contacts_ << frame << ',' << p.pair_class << ',' << p.a << ',' << p.b << ',' << p.rows << ','
              << p.total_force_pn << ',' << p.min_gap_um << '\n';
  }
}

void MechanicsLog::flush() {
  try {
    drain(steps_, *steps_file_);
    if (contacts_file_) drain(contacts_, *contacts_file_);
  } catch (...) {
    flush_failed_ = true;
    throw;
  }
}

void MechanicsLog::finish() {
  if (!steps_file_->is_open()) return;  // already finished (a failed run closes what it can)
  if (!flush_failed_) flush();
  steps_file_->close();
  if (contacts_file_) contacts_file_->close();
}

}  // namespace filosim::pipeline_internal

#pragma once
// Reading a finished run's output folder (docs/outputs.md) for whole-scene checks: the exported
// meshes of each frame as an audit frame, contacts.csv, and the labels present in each
// man_track mask.
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "support/interpenetration_audit.h"

namespace filosim::test {

/// The frames that have meshes/cells_NNN.vtu, ascending.
std::vector<int> mesh_frames(const std::filesystem::path& out);

/// Frame `frame` of meshes/: bodies split by their `cell_label`, filopodia from
/// filopodia_NNN.vtp (`filopodium_label`, `radius_um`), each filopodium's cell from
/// <sequence>_GT/FIL/filopodia.json.
AuditFrame read_mesh_frame(const std::filesystem::path& out, int frame,
                           const std::string& sequence = "01");

struct FrameAudit {
  int frame = 0;
  std::vector<PairSeparation> pairs;
};

/// audit_frame on every frame of mesh_frames(out).
std::vector<FrameAudit> audit_run(const std::filesystem::path& out,
                                  const AuditSettings& settings = {},
                                  const std::string& sequence = "01");

/// The most negative distance over the audit (+infinity when no pair is within reach), and
/// where it is.
struct Deepest {
  double distance_um = std::numeric_limits<double>::infinity();
  int frame = -1;
  std::string a, b;
};
Deepest deepest_penetration(const std::vector<FrameAudit>& audit);

/// One row of contacts.csv.
struct ContactCsvRow {
  int frame = 0;
  std::string pair_class, a, b;
  int rows = 0;
  double total_force_pn = 0.0;
  double min_gap_um = 0.0;
};
std::vector<ContactCsvRow> read_contacts_csv(const std::filesystem::path& file);

/// Frames in which a pair of `pair_class` carries a positive force in contacts.csv, ascending
/// and unique.
std::vector<int> frames_in_contact(const std::vector<ContactCsvRow>& rows,
                                   const std::string& pair_class);
/// Frames in which the audit finds a pair of `pair_class` closer than `touch_um`.
std::vector<int> frames_touching(const std::vector<FrameAudit>& audit,
                                 const std::string& pair_class, double touch_um);

/// Per frame, the labels present in <sequence>_GT/TRA/man_trackNNN.tif (`frames` of them).
std::vector<std::set<int>> track_labels(const std::filesystem::path& out, int frames,
                                        const std::string& sequence = "01");

/// The whole of a text file.
std::string read_text(const std::filesystem::path& file);

/// "3, 5–9, 12": frames as ranges, for reports.
std::string frame_ranges(const std::vector<int>& frames);

}  // namespace filosim::test

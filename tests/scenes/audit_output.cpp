// audit_output OUT [MAX_PENETRATION_UM]: the whole-scene checks of test_paper_scenes on any
// finished run's output folder (tools/bench/paper_runs runs it on the full paper scenes). It
// prints, per contact class, the frames contacts.csv lists and the audit's smallest surface
// distance, then the deepest penetration over all pairs and frames, and the CTC consistency
// of the tracks. Exit status 0 when the deepest penetration is within MAX_PENETRATION_UM
// (default 0.02, issue 7) and the tracks are consistent, 1 otherwise, 2 on unreadable input.
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>

#include "support/ctc_checker.h"
#include "support/run_outputs.h"

namespace {

using namespace filosim::test;

void print_classes(const std::filesystem::path& out, const std::vector<FrameAudit>& audit) {
  std::map<std::string, Deepest> per_class;
  for (const FrameAudit& f : audit) {
    for (const PairSeparation& p : f.pairs) {
      Deepest& d = per_class[p.pair_class];
      if (p.distance_um < d.distance_um) d = {p.distance_um, f.frame, p.a, p.b};
    }
  }
  const auto contacts = std::filesystem::exists(out / "contacts.csv")
                            ? read_contacts_csv(out / "contacts.csv")
                            : std::vector<ContactCsvRow>{};
  for (const char* k :
       {"body-body", "body-filopodium", "filopodium-filopodium", "self", "obstacle"}) {
    const auto frames = frames_in_contact(contacts, k);
    const auto d = per_class.find(k);
    if (frames.empty() && d == per_class.end()) continue;
    std::cout << k << ": contacts.csv frames " << frame_ranges(frames);
    if (d != per_class.end()) {
      std::cout << "; audit smallest distance " << d->second.distance_um << " um (frame "
                << d->second.frame << ", " << d->second.a << " / " << d->second.b << ")";
    }
    std::cout << '\n';
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: audit_output OUT [MAX_PENETRATION_UM]\n";
    return 2;
  }
  try {
    const std::filesystem::path out = argv[1];
    const double limit = argc == 3 ? std::stod(argv[2]) : 0.02;
    const auto audit = audit_run(out);
    std::cout << "frames audited: " << audit.size() << '\n';
    print_classes(out, audit);
    const Deepest d = deepest_penetration(audit);
    std::cout << "smallest surface distance: " << d.distance_um << " um (frame " << d.frame << ", "
              << d.a << " / " << d.b << ")\n";
    const bool deep = d.distance_um < -limit;
    std::cout << "penetration " << (deep ? "DEEPER than " : "within ") << limit << " um\n";
    const auto tracks = ctc_consistent(read_text(out / "01_GT" / "TRA" / "man_track.txt"),
                                       track_labels(out, static_cast<int>(audit.size())));
    std::cout << "CTC tracks: " << (tracks ? "consistent" : tracks.message()) << '\n';
    return deep || !tracks ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "audit_output: " << e.what() << '\n';
    return 2;
  }
}

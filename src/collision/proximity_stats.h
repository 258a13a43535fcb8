#pragma once
// Counters and timings of the proximity layer, for run.json and the benchmark.

namespace filosim {

struct DetectionFigures {
  double refit_s = 0.0;        ///< bottom-up refit of the component trees [s]
  double broadphase_s = 0.0;   ///< collideTT between and within components, with filters [s]
  double narrowphase_s = 0.0;  ///< closest points of every candidate pair [s]
  long candidate_pairs = 0;    ///< primitive pairs whose grown boxes overlap, after filters
  long contacts = 0;           ///< pairs closer than the alarm distance
  long gjk_calls = 0;          ///< Bullet GJK queries
  long epa_calls = 0;          ///< of those, handed to EPA (intersecting cores)

  DetectionFigures& operator+=(const DetectionFigures& o) {
    refit_s += o.refit_s;
    broadphase_s += o.broadphase_s;
    narrowphase_s += o.narrowphase_s;
    candidate_pairs += o.candidate_pairs;
    contacts += o.contacts;
    gjk_calls += o.gjk_calls;
    epa_calls += o.epa_calls;
    return *this;
  }
};

struct ProximityStats {
  long detections = 0;     ///< detect() calls
  DetectionFigures last;   ///< the latest detection
  DetectionFigures total;  ///< summed over all detections
};

}  // namespace filosim

// stance_figures.h: per-stance figures of a run traced at every physics step (stances, the end of
// the leg's travel, peak ground forces, apexes, touchdowns), for the sim tests.
#pragma once

#include <algorithm>
#include <vector>

#include "sim/simulation.h"

namespace hop {

// per-stance figures of a traced run (trace every physics step)
struct StanceFigures {
  int stances = 0, at_end_of_travel = 0;
  double peak_fn = 0;             ///< N, over the run
  std::vector<double> apex_hip;   ///< m, the hip's highest point in each flight
  std::vector<double> touchdowns; ///< s
  std::vector<double> stance_peak_fn;  ///< N, the peak ground force of each stance
};

inline StanceFigures stance_figures(const RunResult& r, double min_flight_s) {
  // a stance begins at the first loaded sample after at least min_flight_s unloaded (a bounce
  // within the stance is not a new stance); the apex is the hip's highest point in between
  StanceFigures f;
  bool in_stance = false, at_end = false;
  double last_loaded = -1e9, apex = 0;
  for (std::size_t i = 1; i < r.trace.size(); ++i) {
    const TraceSample& s = r.trace[i];
    const ServoSample& smp = r.record.samples[i - 1];
    bool loaded = smp.flags & kFootContact;
    f.peak_fn = std::max(f.peak_fn, s.fn);
    if (loaded) {
      if (!in_stance && s.t - last_loaded >= min_flight_s) {
        ++f.stances;
        f.touchdowns.push_back(s.t);
        f.stance_peak_fn.push_back(0);
        if (f.stances > 1) f.apex_hip.push_back(apex);
        at_end = false;
      }
      in_stance = true;
      last_loaded = s.t;
      if (!f.stance_peak_fn.empty()) f.stance_peak_fn.back() = std::max(f.stance_peak_fn.back(), s.fn);
      if ((smp.flags & kLegEndOfTravel) && !at_end) {
        at_end = true;
        ++f.at_end_of_travel;
      }
      apex = s.hip[1];
    } else {
      in_stance = in_stance && s.t - last_loaded < min_flight_s;
      apex = std::max(apex, s.hip[1]);
    }
  }
  return f;
}


}  // namespace hop

// tiebreak.cpp: when several evaluations of a foot share the best objective on the training
// terrains (every one of them falls on none, say), the search cannot choose among them and the first
// was kept. The tie-break runs each of them again on other terrains and keeps the best there
// (docs/tuning.md, "The tie-break"). What is kept depends only on the scores, never on threads.
#include <cstdio>

#include "tune/tune.h"

namespace hop {

std::vector<std::size_t> tied_evaluations(const std::vector<TuneRow>& rows, std::size_t best) {
  std::vector<std::size_t> tied;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].score.objective == rows.at(best).score.objective) tied.push_back(i);
  return tied;
}

std::size_t tiebreak_pick(const std::vector<TiebreakRow>& rows) {
  std::size_t pick = 0;
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (rows[i].score.objective < rows[pick].score.objective) pick = i;
  return rows.at(pick).evaluation;
}

namespace {

std::string failures(const Score& s) { return std::to_string(s.falls + s.sim_errors) + "/" + std::to_string(s.runs); }

const Score& tiebreak_score(const FootTune& t, std::size_t evaluation) {
  for (const TiebreakRow& r : t.tiebreak)
    if (r.evaluation == evaluation) return r.score;
  return t.tiebreak.at(0).score;  // not reached: the kept and the first are among the rows
}

}  // namespace

std::string tiebreak_warning(const FootTune& t, std::size_t tied, int terrains, std::uint64_t seed) {
  const std::size_t first = t.tiebreak.at(0).evaluation;
  const Score& kept = tiebreak_score(t, t.best);
  char y[32];
  std::snprintf(y, sizeof y, "%.6g", t.rows.at(t.best).score.objective);
  std::string w =
      "foot " + t.foot + ": " + std::to_string(tied) + " of " + std::to_string(t.rows.size()) +
      " evaluations share the best objective " + y + " on the training terrains (they cannot tell them apart); " +
      (t.tiebreak.size() < tied ? std::to_string(t.tiebreak.size()) + " distinct, " : std::string()) + "run again on " +
      std::to_string(terrains) + " tie-break terrains (tune.tiebreak_seed " + std::to_string(seed) + "), evaluation " +
      std::to_string(t.best + 1) + " did best (failures " + failures(kept) + ") and is kept";
  std::size_t equal = 0;
  for (const TiebreakRow& r : t.tiebreak) equal += r.score.objective == kept.objective;
  if (equal > 1) w += " as the earliest of " + std::to_string(equal) + " that share the best there too";
  if (first != t.best)
    w += "; the first, evaluation " + std::to_string(first + 1) + ", failed on " + failures(tiebreak_score(t, first)) +
         " there";
  return w;
}

std::string tiebreak_csv(const std::vector<FootTune>& feet) {
  std::string out = "foot,evaluation,objective,falls,sim_errors,runs,distance_m,distance_share,kept\n";
  char b[160];
  for (const FootTune& f : feet)
    for (const TiebreakRow& r : f.tiebreak) {
      const Score& s = r.score;
      std::snprintf(b, sizeof b, "%s,%zu,%.6f,%d,%d,%d,%.3f,%.6f,%d\n", f.foot.c_str(), r.evaluation + 1, s.objective,
                    s.falls, s.sim_errors, s.runs, s.distance_m, s.distance_share, r.evaluation == f.best ? 1 : 0);
      out += b;
    }
  return out;
}

}  // namespace hop

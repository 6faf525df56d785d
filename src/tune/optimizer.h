// optimizer.h: the tuner's search — an NLopt derivative-free algorithm, or CMA-ES (tune/cmaes.h),
// over a box of bounds, some on a log scale, behind a plain objective function (a batch of runs per
// candidate, or a test's synthetic function), evaluated a round of candidates at a time.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace hop {

/// The bounds of one tuned value; with `log` the search moves on log(value) (lo > 0).
struct Bound {
  double lo = 0, hi = 1;
  bool log = false;
};

/// Where a value lies in its box, 0 at lo and 1 at hi (on log(value) for a log bound); the search's
/// own coordinate.
double unit_of(const Bound& b, double value);
double value_of(const Bound& b, double unit);

struct OptimizerSettings {
  std::string algorithm = "LN_NELDERMEAD";  ///< an NLopt name or "cmaes" (tune.optimizer)
  std::uint64_t seed = 1;               ///< NLopt's random seed, or CMA-ES's generator's
  int budget = 40;                      ///< evaluations at most
  int population = 0;                   ///< cmaes: candidates per round; 0 = cmaes_default_population(n)
};

/// The objective: the values (in the bounds' units, one per Bound) to a number to minimise. It may
/// throw to stop the search; the exception reaches the caller of minimize.
using Objective = std::function<double(const std::vector<double>& values)>;
/// A round's objective: each candidate's values to its number, in the candidates' order. The NLopt
/// methods ask rounds of one candidate, CMA-ES rounds of its population (a generation).
using RoundObjective = std::function<std::vector<double>(const std::vector<std::vector<double>>& candidates)>;

struct Minimum {
  std::vector<double> values;  ///< the best values evaluated
  double objective = 0;
  int evaluations = 0;
  std::string stop;            ///< why the search ended (NLopt's result)
};

/// The algorithms tune.optimizer may name: NLopt's, and "cmaes".
const std::vector<std::string>& optimizer_names();

/// Minimises f over the box from `start` (clamped into the bounds), with at most settings.budget
/// evaluations; the first evaluation is `start`. Deterministic: the same settings, start and
/// objective values give the same sequence of evaluations.
Minimum minimize(const std::vector<Bound>& bounds, const std::vector<double>& start, const OptimizerSettings& settings,
                 const Objective& f);
/// The same, a round of candidates at a time. cmaes: the first round is `start` alone, then rounds
/// of the population from a search distribution centred on it with a step of a quarter of the box;
/// the last round is cut to the budget.
Minimum minimize_rounds(const std::vector<Bound>& bounds, const std::vector<double>& start,
                        const OptimizerSettings& settings, const RoundObjective& f);

}  // namespace hop

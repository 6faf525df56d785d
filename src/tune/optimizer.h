// optimizer.h: the tuner's search — an NLopt derivative-free algorithm over a box of bounds, some on
// a log scale, behind a plain objective function (a batch of runs, or a test's synthetic function).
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
  std::string algorithm = "LN_NELDERMEAD";  ///< an NLopt name (tune.optimizer)
  std::uint64_t seed = 1;               ///< NLopt's random seed
  int budget = 40;                      ///< evaluations at most
};

/// The objective: the values (in the bounds' units, one per Bound) to a number to minimise. It may
/// throw to stop the search; the exception reaches the caller of minimize.
using Objective = std::function<double(const std::vector<double>& values)>;

struct Minimum {
  std::vector<double> values;  ///< the best values evaluated
  double objective = 0;
  int evaluations = 0;
  std::string stop;            ///< why the search ended (NLopt's result)
};

/// The NLopt algorithms tune.optimizer may name.
const std::vector<std::string>& optimizer_names();

/// Minimises f over the box from `start` (clamped into the bounds), with at most settings.budget
/// evaluations; the first evaluation is `start`. Deterministic: the same settings, start and
/// objective values give the same sequence of evaluations.
Minimum minimize(const std::vector<Bound>& bounds, const std::vector<double>& start, const OptimizerSettings& settings,
                 const Objective& f);

}  // namespace hop

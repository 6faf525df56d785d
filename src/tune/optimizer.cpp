// optimizer.cpp: the NLopt and CMA-ES searches in the unit box (every bound mapped onto [0, 1]).
#include "tune/optimizer.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>

#include <nlopt.hpp>

#include "tune/cmaes.h"

namespace hop {

namespace {

struct Algorithm {
  const char* name;
  nlopt::algorithm id;
};
// the derivative-free methods measured for the tuner (docs/tuning.md, "Which optimiser")
constexpr Algorithm kAlgorithms[] = {{"LN_BOBYQA", nlopt::LN_BOBYQA},
                                     {"LN_SBPLX", nlopt::LN_SBPLX},
                                     {"LN_NELDERMEAD", nlopt::LN_NELDERMEAD},
                                     {"LN_COBYLA", nlopt::LN_COBYLA},
                                     {"GN_CRS2_LM", nlopt::GN_CRS2_LM}};
constexpr const char* kCmaEs = "cmaes";
constexpr double kFirstStep = 0.25;  // a quarter of the box: NLopt's first step, CMA-ES's first sigma
constexpr double kStepTolerance = 1e-4;  // a ten-thousandth of each box: finer than any batch can tell apart

nlopt::algorithm algorithm_id(const std::string& name) {
  for (const Algorithm& a : kAlgorithms)
    if (name == a.name) return a.id;
  throw std::invalid_argument("unknown NLopt algorithm '" + name + "'");
}

const char* result_name(nlopt::result r) {
  switch (r) {
    case nlopt::MAXEVAL_REACHED: return "budget used";
    case nlopt::XTOL_REACHED: return "converged (step below tolerance)";
    case nlopt::FTOL_REACHED: return "converged (objective change below tolerance)";
    case nlopt::STOPVAL_REACHED: return "objective reached its floor";
    case nlopt::ROUNDOFF_LIMITED: return "stopped by round-off";
    default: return "stopped";
  }
}

// counts an evaluation and keeps the best; a value that is not finite counts as the largest
double keep_best(Minimum& best, const std::vector<double>& values, double y) {
  ++best.evaluations;
  if (!std::isfinite(y)) y = std::numeric_limits<double>::max();
  if (best.evaluations == 1 || y < best.objective) {
    best.objective = y;
    best.values = values;
  }
  return y;
}

struct Search {
  const std::vector<Bound>* bounds;
  std::vector<double> start, start_units;  // a coordinate at its start is the start value exactly
  const RoundObjective* f;
  int budget = 0;
  Minimum best;
  std::exception_ptr error;  // the objective's own exception (NLopt would turn it into a failure)
};

double call(unsigned n, const double* u, double*, void* data) {
  Search& s = *static_cast<Search*>(data);
  if (s.best.evaluations >= s.budget) throw nlopt::forced_stop();  // a method that overshoots its maxeval
  std::vector<double> values(n);
  for (unsigned i = 0; i < n; ++i)
    values[i] = u[i] == s.start_units[i] ? s.start[i] : value_of((*s.bounds)[i], std::clamp(u[i], 0.0, 1.0));
  double y = 0;
  try {
    y = (*s.f)({values}).at(0);
  } catch (...) {
    s.error = std::current_exception();
    throw nlopt::forced_stop();
  }
  return keep_best(s.best, values, y);
}

// the start in the box: a value outside its bounds starts at its bound
std::vector<double> start_in_box(const std::vector<Bound>& bounds, const std::vector<double>& start) {
  std::vector<double> x;
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    const double u = unit_of(bounds[i], start[i]);
    x.push_back(u > 0 && u < 1 ? start[i] : value_of(bounds[i], u));
  }
  return x;
}

// CMA-ES: the start alone, then generations until the budget or a step below the tolerance
Minimum minimize_cmaes(const std::vector<Bound>& bounds, const std::vector<double>& start,
                       const OptimizerSettings& settings, const RoundObjective& f) {
  const int n = static_cast<int>(bounds.size());
  const int lambda = settings.population > 0 ? settings.population : cmaes_default_population(n);
  Minimum best;
  const std::vector<double> x0 = start_in_box(bounds, start);
  keep_best(best, x0, f({x0}).at(0));
  std::vector<double> u0;
  for (int i = 0; i < n; ++i) u0.push_back(unit_of(bounds[i], x0[i]));
  CmaEs es(u0, kFirstStep, lambda, settings.seed);
  best.stop = "budget used";
  while (best.evaluations < settings.budget) {
    std::vector<std::vector<double>> round = es.ask();
    round.resize(std::min<std::size_t>(round.size(), settings.budget - best.evaluations));
    for (std::vector<double>& c : round)
      for (int i = 0; i < n; ++i) c[i] = value_of(bounds[i], c[i]);
    const std::vector<double> y = f(round);
    std::vector<double> kept;
    for (std::size_t j = 0; j < round.size(); ++j) kept.push_back(keep_best(best, round[j], y.at(j)));
    if (static_cast<int>(round.size()) < lambda) break;  // the budget cut the round: nothing to learn from it
    es.tell(kept);
    if (es.largest_step() < kStepTolerance) {
      best.stop = result_name(nlopt::XTOL_REACHED);
      break;
    }
  }
  return best;
}

}  // namespace

double unit_of(const Bound& b, double value) {
  const double u = b.log ? std::log(value / b.lo) / std::log(b.hi / b.lo) : (value - b.lo) / (b.hi - b.lo);
  return std::clamp(u, 0.0, 1.0);
}

double value_of(const Bound& b, double unit) {
  if (unit <= 0) return b.lo;  // the bounds exactly, not a rounding of them
  if (unit >= 1) return b.hi;
  return b.log ? b.lo * std::exp(unit * std::log(b.hi / b.lo)) : b.lo + unit * (b.hi - b.lo);
}

const std::vector<std::string>& optimizer_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Algorithm& a : kAlgorithms) n.push_back(a.name);
    n.push_back(kCmaEs);
    return n;
  }();
  return names;
}

Minimum minimize(const std::vector<Bound>& bounds, const std::vector<double>& start, const OptimizerSettings& settings,
                 const Objective& f) {
  return minimize_rounds(bounds, start, settings, [&](const std::vector<std::vector<double>>& round) {
    std::vector<double> y;
    for (const std::vector<double>& x : round) y.push_back(f(x));
    return y;
  });
}

Minimum minimize_rounds(const std::vector<Bound>& bounds, const std::vector<double>& start,
                        const OptimizerSettings& settings, const RoundObjective& f) {
  const unsigned n = static_cast<unsigned>(bounds.size());
  if (n == 0 || start.size() != n) throw std::invalid_argument("minimize: one start value per bound is needed");
  if (settings.algorithm == kCmaEs) return minimize_cmaes(bounds, start, settings, f);
  nlopt::opt opt(algorithm_id(settings.algorithm), n);
  nlopt::srand(settings.seed);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_maxeval(settings.budget);
  opt.set_xtol_abs(kStepTolerance);
  opt.set_initial_step(std::vector<double>(n, kFirstStep));
  Search s{&bounds, {}, {}, &f, settings.budget, {}, nullptr};
  opt.set_min_objective(call, &s);
  std::vector<double> u(n);
  for (unsigned i = 0; i < n; ++i) u[i] = unit_of(bounds[i], start[i]);
  s.start = start_in_box(bounds, start);
  s.start_units = u;
  double y = 0;
  try {
    s.best.stop = result_name(opt.optimize(u, y));
  } catch (const nlopt::forced_stop&) {
    s.best.stop = "budget used";
  } catch (const nlopt::roundoff_limited&) {
    s.best.stop = result_name(nlopt::ROUNDOFF_LIMITED);
  }
  if (s.error) std::rethrow_exception(s.error);
  return s.best;
}

}  // namespace hop

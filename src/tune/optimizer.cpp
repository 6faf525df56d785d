// optimizer.cpp: the NLopt search in the unit box (every bound mapped onto [0, 1]).
#include "tune/optimizer.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>

#include <nlopt.hpp>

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

struct Search {
  const std::vector<Bound>* bounds;
  std::vector<double> start, start_units;  // a coordinate at its start is the start value exactly
  const Objective* f;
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
    y = (*s.f)(values);
  } catch (...) {
    s.error = std::current_exception();
    throw nlopt::forced_stop();
  }
  ++s.best.evaluations;
  if (!std::isfinite(y)) y = std::numeric_limits<double>::max();
  if (s.best.evaluations == 1 || y < s.best.objective) {
    s.best.objective = y;
    s.best.values = values;
  }
  return y;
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
    return n;
  }();
  return names;
}

Minimum minimize(const std::vector<Bound>& bounds, const std::vector<double>& start, const OptimizerSettings& settings,
                 const Objective& f) {
  const unsigned n = static_cast<unsigned>(bounds.size());
  if (n == 0 || start.size() != n) throw std::invalid_argument("minimize: one start value per bound is needed");
  nlopt::opt opt(algorithm_id(settings.algorithm), n);
  nlopt::srand(settings.seed);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_maxeval(settings.budget);
  opt.set_xtol_abs(1e-4);  // a ten-thousandth of each box: finer than any batch can tell apart
  opt.set_initial_step(std::vector<double>(n, 0.25));
  Search s{&bounds, {}, {}, &f, settings.budget, {}, nullptr};
  opt.set_min_objective(call, &s);
  std::vector<double> u(n);
  for (unsigned i = 0; i < n; ++i) {
    u[i] = unit_of(bounds[i], start[i]);
    s.start.push_back(u[i] > 0 && u[i] < 1 ? start[i] : value_of(bounds[i], u[i]));  // a start outside: its bound
  }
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

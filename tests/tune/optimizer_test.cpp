// optimizer_test.cpp: the tuner's search on synthetic objectives with known optima, its bounds and
// log scales, its determinism, and tune_foot and the score with an objective plugged in.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "config/tune_keys.h"
#include "report/report_tune.h"
#include "tune/tune.h"
#include "util/hash.h"

using namespace hop;

namespace {

// a sphere in each box's unit coordinate, minimum 0 at `opt`
double sphere(const std::vector<Bound>& b, const std::vector<double>& x, const std::vector<double>& opt) {
  double s = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = unit_of(b[i], x[i]) - unit_of(b[i], opt[i]);
    s += d * d;
  }
  return s;
}

// deterministic noise of SD about `sd` from the point itself (the same point, the same noise)
double noise(const std::vector<double>& x, double sd) {
  std::string key;
  for (double v : x) key += std::to_string(v) + ",";
  const double u = static_cast<double>(fnv1a(key) % 1000000) / 1e6;  // uniform [0, 1)
  return sd * std::sqrt(12.0) * (u - 0.5);
}

const std::vector<Bound> kBox = {{0, 10, false}, {1, 1000, true}, {-2, 2, false}, {0.01, 1, true}};
const std::vector<double> kOpt = {3, 50, 0.5, 0.1};
const std::vector<double> kStart = {5, 10, 0, 0.5};

double unit_distance(const std::vector<double>& x) { return std::sqrt(sphere(kBox, x, kOpt)); }

// a round evaluator from a function of one candidate's values
RoundEvaluator each_candidate(const std::function<double(const std::vector<double>&)>& f) {
  return [f](const std::vector<std::vector<double>>& xs, int) {
    std::vector<Score> s(xs.size());
    for (std::size_t j = 0; j < xs.size(); ++j) s[j].objective = f(xs[j]);
    return s;
  };
}

}  // namespace

TEST_CASE("tune optimizer: unit coordinates map onto the bounds, linear and log", "[tune]") {
  CHECK(value_of(kBox[1], 0.5) == Approx(std::sqrt(1000.0)));
  CHECK(unit_of(kBox[1], 1000) == 1);
  CHECK(value_of(kBox[0], unit_of(kBox[0], 3.7)) == Approx(3.7));
  CHECK(unit_of(kBox[2], -5) == 0);  // clamped
}

TEST_CASE("tune optimizer: each method finds a sphere's known optimum within tolerance", "[tune]") {
  for (const char* algo : {"LN_BOBYQA", "LN_SBPLX", "LN_NELDERMEAD", "LN_COBYLA"}) {
    INFO(algo);
    int calls = 0;
    const Minimum m = minimize(kBox, kStart, {algo, 1, 300}, [&](const std::vector<double>& x) {
      ++calls;
      return sphere(kBox, x, kOpt);
    });
    CHECK(m.evaluations == calls);
    CHECK(calls <= 300);
    CHECK(unit_distance(m.values) < 0.01);
    CHECK(m.values[1] == Approx(50).epsilon(0.05));
  }
}

TEST_CASE("tune optimizer: a noisy sphere's optimum within the noise's reach", "[tune]") {
  // noise of SD 0.01 on an objective whose value is 0.01 at a unit distance of 0.1
  for (const char* algo : {"LN_BOBYQA", "LN_SBPLX"}) {
    INFO(algo);
    const Minimum m = minimize(kBox, kStart, {algo, 1, 200}, [&](const std::vector<double>& x) {
      return sphere(kBox, x, kOpt) + noise(x, 0.01);
    });
    CHECK(unit_distance(m.values) < 0.2);
  }
}

TEST_CASE("tune optimizer: the first evaluation is the start and the budget is a hard limit", "[tune]") {
  for (const char* algo : {"LN_BOBYQA", "LN_SBPLX", "LN_NELDERMEAD", "LN_COBYLA", "GN_CRS2_LM"}) {
    INFO(algo);
    std::vector<std::vector<double>> seen;
    const Minimum m = minimize(kBox, kStart, {algo, 1, 7}, [&](const std::vector<double>& x) {
      seen.push_back(x);
      return sphere(kBox, x, kOpt);
    });
    REQUIRE(seen.size() <= 7u);
    // a global method starts from its own random population; BOBYQA moves a start closer than its
    // first step (a quarter of the box) to a bound inward by that step
    const std::string a = algo;
    if (a != "GN_CRS2_LM")
      for (std::size_t i = 0; i < kStart.size(); ++i) {
        const double d = unit_of(kBox[i], seen[0][i]) - unit_of(kBox[i], kStart[i]);
        if (a == "LN_BOBYQA")
          CHECK(std::fabs(d) <= 0.25 + 1e-12);
        else
          CHECK(seen[0][i] == Approx(kStart[i]));
      }
    CHECK(m.evaluations == static_cast<int>(seen.size()));
  }
}

TEST_CASE("tune optimizer: the same seed gives the same evaluations, another seed others", "[tune]") {
  auto run = [](std::uint64_t seed) {
    std::vector<double> ys;
    minimize(kBox, kStart, {"GN_CRS2_LM", seed, 60}, [&](const std::vector<double>& x) {
      ys.push_back(sphere(kBox, x, kOpt));
      return ys.back();
    });
    return ys;
  };
  CHECK(run(3) == run(3));
  CHECK(run(3) != run(4));
}

TEST_CASE("tune optimizer: an objective's exception reaches the caller", "[tune]") {
  struct Stop {};
  int calls = 0;
  CHECK_THROWS_AS(minimize(kBox, kStart, {"LN_BOBYQA", 1, 50},
                           [&](const std::vector<double>&) -> double {
                             if (++calls == 3) throw Stop{};
                             return 1.0;
                           }),
                  Stop);
  CHECK(calls == 3);
}

TEST_CASE("tune: tune_foot finds a plugged-in objective's optimum and warns of a best at a bound", "[tune]") {
  Config c = default_config();
  c.tune.parameters = {"controller.stance_kp 30 750 log", "controller.speed_gain 0.05 0.6"};
  c.tune.budget = 120;
  // the optimum: stance_kp 200 (inside), speed_gain beyond the upper bound (so at it)
  const FootTune t = tune_foot(c, "B", each_candidate([](const std::vector<double>& x) {
    return std::pow(std::log(x[0] / 200), 2) + std::pow(x[1] - 0.9, 2);
  }));
  REQUIRE(!t.rows.empty());
  CHECK(t.rows.size() <= 120u);
  CHECK(t.rows[0].values[0] == Approx(150));  // the config's own value first
  CHECK(t.rows[t.best].values[0] == Approx(200).epsilon(0.03));
  CHECK(t.rows[t.best].values[1] == Approx(0.6).epsilon(0.01));
  REQUIRE(t.warnings.size() == 1);
  CHECK(t.warnings[0].find("controller.speed_gain") != std::string::npos);
  CHECK(t.warnings[0].find("upper bound 0.6") != std::string::npos);
}

TEST_CASE("tune: a best shared by several evaluations is warned of, with how many and the one kept", "[tune]") {
  auto rows_of = [](const std::vector<double>& objectives) {
    std::vector<TuneRow> rows;
    for (double y : objectives) {
      Score sc;
      sc.objective = y;
      rows.push_back({"C", static_cast<int>(rows.size()) + 1, 0, {150}, sc});
    }
    return rows;
  };
  const std::string w = tie_warning("C", rows_of({0.5, 0, 0.3, 0, 0}), 1);
  CHECK(w.find("foot C: 3 of 5 evaluations share the best objective 0, the first at evaluation 2 (kept)") !=
        std::string::npos);
  CHECK(tie_warning("C", rows_of({0.5, 0.1, 0.3}), 1).empty());
  CHECK(tie_warning("C", rows_of({0.25}), 0).empty());
  // an objective that saturates, as falls and distance do when no training terrain trips the foot
  Config c = default_config();
  c.tune.parameters = {"controller.stance_kp 30 750 log", "controller.speed_gain 0.05 0.6"};
  c.tune.budget = 20;
  const FootTune t =
      tune_foot(c, "B", each_candidate([](const std::vector<double>& x) { return x[0] < 400 ? 0.0 : 1.0; }));
  REQUIRE(!t.warnings.empty());
  CHECK(t.best == 0);
  CHECK(t.warnings.back().find("evaluations share the best objective 0, the first at evaluation 1") != std::string::npos);
}

TEST_CASE("tune: the tie-break runs every evaluation sharing the best again and keeps the best there", "[tune]") {
  Config c = default_config();
  c.tune.parameters = {"controller.stance_kp 30 750 log", "controller.speed_gain 0.05 0.6"};
  c.tune.budget = 20;
  c.tune.tiebreak_terrains = 50;
  // training: every stance_kp below 400 saturates at 0; on the tie-break terrains, the farther from
  // 200 the worse, so the first tied (the config's own 150) is not the one kept
  std::vector<int> asked;
  std::vector<double> seen;
  const TiebreakEvaluator tb = [&](const std::vector<std::vector<double>>& xs, const std::vector<int>& evaluations) {
    asked = evaluations;
    std::vector<Score> out;
    for (const std::vector<double>& x : xs) {
      seen.push_back(x[0]);
      Score s;
      s.runs = 50;
      s.falls = static_cast<int>(std::fabs(std::log(x[0] / 200)) * 20);
      s.objective = std::fabs(std::log(x[0] / 200));
      out.push_back(s);
    }
    return out;
  };
  const FootTune t =
      tune_foot(c, "B", each_candidate([](const std::vector<double>& x) { return x[0] < 400 ? 0.0 : 1.0; }), tb);
  const std::vector<std::size_t> tied = tied_evaluations(t.rows, 0);
  REQUIRE(tied.size() > 1);
  // each distinct candidate once, numbered as tune.csv's evaluations, in their order
  std::vector<std::size_t> distinct;
  for (std::size_t i : tied) {
    bool again = false;
    for (std::size_t d : distinct) again = again || t.rows[d].values == t.rows[i].values;
    if (!again) distinct.push_back(i);
  }
  REQUIRE(t.tiebreak.size() == distinct.size());
  REQUIRE(asked.size() == distinct.size());
  for (std::size_t j = 0; j < distinct.size(); ++j) {
    CHECK(asked[j] == static_cast<int>(distinct[j]) + 1);
    CHECK(seen[j] == t.rows[distinct[j]].values[0]);
    CHECK(t.tiebreak[j].evaluation == distinct[j]);
  }
  double closest = 1e9;
  for (std::size_t i : tied) closest = std::min(closest, std::fabs(std::log(t.rows[i].values[0] / 200)));
  CHECK(std::fabs(std::log(t.rows[t.best].values[0] / 200)) == closest);
  CHECK(t.best != 0);
  REQUIRE(!t.warnings.empty());
  const std::string& w = t.warnings.back();
  CHECK(w.find(std::to_string(tied.size()) + " of " + std::to_string(t.rows.size()) +
               " evaluations share the best objective 0") != std::string::npos);
  CHECK(w.find("run again on 50 tie-break terrains (tune.tiebreak_seed 3003), evaluation " +
               std::to_string(t.best + 1) + " did best") != std::string::npos);
  CHECK(w.find("the first, evaluation 1, failed on") != std::string::npos);
  // tiebreak.csv: a row per tied evaluation, the kept one marked
  const std::string csv = tiebreak_csv({t});
  CHECK(csv.rfind("foot,evaluation,objective,falls,sim_errors,runs,distance_m,distance_share,kept\n", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == static_cast<long>(distinct.size()) + 1);
  CHECK(csv.find("B," + std::to_string(t.best + 1) + ",") != std::string::npos);
  CHECK(csv.find(",1\n") != std::string::npos);
  CHECK(csv.find(",1\n") == csv.rfind(",1\n"));  // one kept
  // equal tie-break scores: the earliest evaluation
  CHECK(tiebreak_pick({{4, Score{}}, {7, Score{}}, {9, Score{}}}) == 4);
  // without ties, no tie-break runs
  asked.clear();
  const FootTune one = tune_foot(c, "B", each_candidate([](const std::vector<double>& x) {
                                   return std::pow(std::log(x[0] / 200), 2) + std::pow(x[1] - 0.3, 2);
                                 }), tb);
  CHECK(asked.empty());
  CHECK(one.tiebreak.empty());
}

TEST_CASE("tune: the objective is the failure share plus lambda times the distance shortfall", "[tune]") {
  Config c = default_config();
  c.controller.desired_speed = 1.0;
  c.batch.duration_s = 10;
  c.tune.distance_weight = 0.5;
  std::vector<RunRow> rows(4);
  rows[0].distance_m = 10;                                     // the full distance
  rows[1].distance_m = 20;                                     // more counts as full
  rows[2].distance_m = 5, rows[2].outcome = Outcome::fell;     // half, and a fall
  rows[3].distance_m = NAN, rows[3].outcome = Outcome::sim_error;  // no distance, a failure
  const Score s = score_runs(rows, c);
  CHECK(s.falls == 1);
  CHECK(s.sim_errors == 1);
  CHECK(s.distance_share == Approx((1 + 1 + 0.5 + 0) / 4.0));
  CHECK(s.objective == Approx(2 / 4.0 + 0.5 * (1 - 0.625)));
}

TEST_CASE("tune keys: tune.parameters refuses what it cannot tune, naming the entry", "[tune]") {
  CHECK(tune_parameters_problem({}).find("empty") != std::string::npos);
  CHECK(tune_parameters_problem({"controller.stance_kpp 1 2"}).find("'controller.stance_kpp' is not a config key") !=
        std::string::npos);
  CHECK(tune_parameters_problem({"controller.max_leg_angle 0.1 2"}).find("outside the key's range [0.0, 1.5]") !=
        std::string::npos);
  CHECK(tune_parameters_problem({"controller.stance_kp 0 100 log"}).find("positive lower bound") != std::string::npos);
  CHECK(tune_parameters_problem({"controller.stance_kp 10 5"}).find("below the upper") != std::string::npos);
  CHECK(tune_parameters_problem({"batch.duration_s 1 2"}).find("cannot be tuned") != std::string::npos);
  CHECK(tune_parameters_problem({"controller.stance_kp 1 2", "controller.stance_kp 1 3"}).find("twice") !=
        std::string::npos);
  CHECK(tune_parameters_problem({"controller.stance_kp 1 2 lin"}).find("is not \"KEY LO HI\"") != std::string::npos);
  CHECK(tune_parameters_problem(default_config().tune.parameters).empty());
  Config c = default_config();
  c.tune.parameters = {"controller.stance_kp 30 750", "feet.C.toe_preload 0 1", "feet.A.ankle_spring 1 2"};
  // each foot's own keys for it only
  std::vector<std::string> keys;
  for (const TuneParameter& p : tune_parameters_for(c, "C")) keys.push_back(p.key);
  CHECK(keys == std::vector<std::string>{"controller.stance_kp", "feet.C.toe_preload"});
}

TEST_CASE("tune report: each foot has its two charts, its best values, the held-out table and its warnings",
          "[tune]") {
  TuneReportFoot f;
  f.foot = "C";
  f.keys = {"controller.stance_kp", "feet.C.toe_preload"};
  f.objective = {0.5, 0.25, 0.75};
  f.units = {{0.5, 0.1}, {0.7, 0.0}, {0.2, 0.9}};
  f.best = 1;
  f.best_values = {335.4, 0};
  f.held_out.verdict = "b_better";
  f.held_out.p_exact = 0.0156;
  f.default_failures = 7, f.tuned_failures = 0, f.held_out_runs = 48;
  f.warnings = {"foot C: feet.C.toe_preload = 0 is within 2 % of its lower bound 0 <widen>"};
  TuneReportFoot empty;
  empty.foot = "A";  // no evaluation: no section
  const std::string html = tune_report_html({f, empty}, "LN_BOBYQA", 3);
  CHECK(html.find("tune-objective-C") != std::string::npos);
  CHECK(html.find("tune-paths-C") != std::string::npos);
  CHECK(html.find("Foot A") == std::string::npos);
  CHECK(html.find("335.4") != std::string::npos);
  CHECK(html.find("tuned better") != std::string::npos);
  CHECK(html.find("&lt;widen&gt;") != std::string::npos);
  CHECK(html.find("<widen>") == std::string::npos);
}

// cmaes_test.cpp: CMA-ES against its known behaviour on standard functions — the sphere, Rosenbrock's
// valley, a noisy sphere — its bounds, its determinism, and its rounds in minimize_rounds and tune_foot.
#include <catch2/catch.hpp>

#include <cmath>

#include "tune/cmaes.h"
#include "tune/tune.h"
#include "util/hash.h"

using namespace hop;

namespace {

// the generator alone: generations of ask/tell until `evaluations`, the best value and point
struct Run {
  double best = 1e300;
  std::vector<double> at;
  int evaluations = 0;
};
Run run_es(const std::function<double(const std::vector<double>&)>& f, int n, double start, int budget,
           std::uint64_t seed = 1, int lambda = 0) {
  CmaEs es(std::vector<double>(static_cast<std::size_t>(n), start), 0.25,
           lambda > 0 ? lambda : cmaes_default_population(n), seed);
  Run r;
  while (r.evaluations + es.lambda() <= budget) {
    const std::vector<std::vector<double>> xs = es.ask();
    std::vector<double> y;
    for (const std::vector<double>& x : xs) {
      y.push_back(f(x));
      ++r.evaluations;
      if (y.back() < r.best) r.best = y.back(), r.at = x;
    }
    es.tell(y);
  }
  return r;
}

// the functions in the unit box, each with its minimum 0 at 0.3 in every coordinate
double sphere(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += (v - 0.3) * (v - 0.3);
  return s;
}
// Rosenbrock's valley on z = 4 (x - 0.3) + 1: its minimum at z = 1, i.e. x = 0.3
double rosenbrock(const std::vector<double>& x) {
  double s = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double a = 4 * (x[i] - 0.3) + 1, b = 4 * (x[i + 1] - 0.3) + 1;
    s += 100 * (b - a * a) * (b - a * a) + (1 - a) * (1 - a);
  }
  return s;
}
// deterministic noise, uniform with SD `sd`, from the point itself
double noise(const std::vector<double>& x, double sd) {
  std::string key;
  for (double v : x) key += std::to_string(v) + ",";
  const double u = static_cast<double>(fnv1a(key) % 1000000) / 1e6;
  return sd * std::sqrt(12.0) * (u - 0.5);
}
double distance(const std::vector<double>& x) { return std::sqrt(sphere(x)); }

}  // namespace

TEST_CASE("tune cmaes: the default population is 4 + floor(3 ln n)", "[tune]") {
  CHECK(cmaes_default_population(1) == 4);
  CHECK(cmaes_default_population(2) == 6);
  CHECK(cmaes_default_population(10) == 10);
  CHECK(cmaes_default_population(15) == 12);
}

TEST_CASE("tune cmaes: a 10-D sphere's optimum to 1e-6 within 2000 evaluations", "[tune]") {
  const Run r = run_es(sphere, 10, 0.7, 2000);
  CHECK(r.best < 1e-6);
  CHECK(distance(r.at) < 1e-3);
}

TEST_CASE("tune cmaes: a 4-D Rosenbrock valley's optimum within 4000 evaluations", "[tune]") {
  // the valley is curved: the covariance must learn its direction (a plain step-size search stalls)
  const Run r = run_es(rosenbrock, 4, 0.7, 4000);
  CHECK(r.best < 1e-6);
  CHECK(distance(r.at) < 1e-3);
}

TEST_CASE("tune cmaes: a noisy sphere's optimum within the noise's reach", "[tune]") {
  // noise of SD 0.01 on a sphere whose value is 0.01 at a distance of 0.1: nothing finer can be told
  const Run r = run_es([](const std::vector<double>& x) { return sphere(x) + noise(x, 0.01); }, 10, 0.7, 1000);
  CHECK(distance(r.at) < 0.2);
}

TEST_CASE("tune cmaes: every candidate lies in the box, even with the optimum outside it", "[tune]") {
  // the optimum at -0.5 in every coordinate: the search presses against the lower bounds
  CmaEs es(std::vector<double>(5, 0.1), 0.25, 8, 7);
  double best = 1e300;
  for (int g = 0; g < 60; ++g) {
    const std::vector<std::vector<double>> xs = es.ask();
    std::vector<double> y;
    for (const std::vector<double>& x : xs) {
      for (double v : x) {
        CHECK(v >= 0.0);
        CHECK(v <= 1.0);
      }
      double s = 0;
      for (double v : x) s += (v + 0.5) * (v + 0.5);
      y.push_back(s);
      best = std::min(best, s);
    }
    es.tell(y);
  }
  CHECK(best < 5 * 0.51 * 0.51);  // within 0.01 of the bound in every coordinate (0.25 each at it)
}

TEST_CASE("tune cmaes: the same seed gives the same sequence, another seed another", "[tune]") {
  auto points = [](std::uint64_t seed) {
    std::vector<std::vector<double>> all;
    CmaEs es(std::vector<double>(4, 0.5), 0.25, 6, seed);
    for (int g = 0; g < 5; ++g) {
      const std::vector<std::vector<double>> xs = es.ask();
      std::vector<double> y;
      for (const std::vector<double>& x : xs) y.push_back(sphere(x));
      es.tell(y);
      all.insert(all.end(), xs.begin(), xs.end());
    }
    return all;
  };
  CHECK(points(11) == points(11));
  CHECK(points(11) != points(12));
}

TEST_CASE("tune cmaes: minimize_rounds asks the start alone, then rounds of the population, cut to the budget",
          "[tune]") {
  const std::vector<Bound> box = {{0, 10, false}, {1, 1000, true}, {-2, 2, false}};
  const std::vector<double> start = {5, 10, 0};
  std::vector<std::size_t> sizes;
  const Minimum m = minimize_rounds(box, start, {"cmaes", 3, 20, 6}, [&](const std::vector<std::vector<double>>& xs) {
    sizes.push_back(xs.size());
    std::vector<double> y;
    for (const std::vector<double>& x : xs) {
      for (std::size_t i = 0; i < x.size(); ++i) {
        CHECK(x[i] >= box[i].lo);
        CHECK(x[i] <= box[i].hi);
      }
      y.push_back(std::pow(x[0] - 3, 2) + std::pow(std::log(x[1] / 50), 2) + x[2] * x[2]);
    }
    if (sizes.size() == 1) CHECK(xs[0] == start);
    return y;
  });
  CHECK(sizes == std::vector<std::size_t>{1, 6, 6, 6, 1});
  CHECK(m.evaluations == 20);
  CHECK(m.stop == "budget used");
}

TEST_CASE("tune cmaes: tune_foot numbers the rounds and the candidates in them and finds the optimum", "[tune]") {
  Config c = default_config();
  c.tune.parameters = {"controller.stance_kp 30 750 log", "controller.speed_gain 0.05 0.6"};
  c.tune.optimizer = "cmaes";
  c.tune.budget = 301;
  c.tune.population = 0;  // 4 + floor(3 ln 2) = 6
  const FootTune t = tune_foot(c, "B", [](const std::vector<std::vector<double>>& xs, int) {
    std::vector<Score> s(xs.size());
    for (std::size_t j = 0; j < xs.size(); ++j)
      s[j].objective = std::pow(std::log(xs[j][0] / 200), 2) + std::pow(xs[j][1] - 0.3, 2);
    return s;
  });
  REQUIRE(t.rows.size() >= 7u);
  CHECK(t.rows[0].round == 1);
  CHECK(t.rows[0].values[0] == Approx(150));
  CHECK(t.rows[1].round == 2);
  CHECK(t.rows[1].candidate == 0);
  CHECK(t.rows[6].round == 2);
  CHECK(t.rows[6].candidate == 5);
  CHECK(t.rows[t.best].values[0] == Approx(200).epsilon(0.01));
  CHECK(t.rows[t.best].values[1] == Approx(0.3).epsilon(0.01));
  CHECK(t.warnings.empty());
}

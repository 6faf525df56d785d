// compare_pairs_test.cpp: which pairs compare_pairs compares — every pair of a small batch, a
// linear number for a batch of many variants (bad input: 1000 variants once wrote a 60 MB
// comparisons.csv).
#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <vector>

#include "eval/summary.h"
#include "tests/eval/synthetic.h"

using namespace hop;

namespace {

// terrains x feet x variants "v0".."v{n-1}", in config order (variant fastest), one class
std::vector<RunRow> batch(int terrains, const std::vector<std::string>& feet, int variants) {
  std::vector<RunRow> runs;
  for (int t = 0; t < terrains; ++t)
    for (const std::string& f : feet)
      for (int v = 0; v < variants; ++v)
        runs.push_back(synth::run_row(t, "hills", f, "v" + std::to_string(v), (t + v) % 3 == 0 ? "fell" : "completed"));
  return runs;
}

std::set<std::pair<std::string, std::string>> pairs_of(const std::vector<ComparisonRow>& rows) {
  std::set<std::pair<std::string, std::string>> p;
  for (const ComparisonRow& r : rows) {
    CHECK(r.a < r.b);
    p.insert({r.a, r.b});
  }
  return p;
}

}  // namespace

TEST_CASE("compare_pairs: every pair while there are at most 32 labels", "[eval][summary]") {
  // 3 feet x 10 variants = 30 labels: 435 pairs, each for class hills and all
  std::vector<ComparisonRow> rows = compare_pairs(batch(4, {"A", "B", "C"}, 10), 0.05);
  CHECK(pairs_of(rows).size() == 30 * 29 / 2);
  CHECK(rows.size() == 2 * 30 * 29 / 2);
}

TEST_CASE("compare_pairs: many variants are compared with the first, and the feet within each", "[eval][summary]") {
  const int variants = 40;  // 3 x 40 = 120 labels
  std::vector<ComparisonRow> rows = compare_pairs(batch(3, {"A", "B", "C"}, variants), 0.05);
  auto pairs = pairs_of(rows);
  // per foot: every other variant against v0; per variant: A-B, A-C, B-C
  CHECK(pairs.size() == static_cast<std::size_t>(3 * (variants - 1) + 3 * variants));
  CHECK(rows.size() == 2 * pairs.size());
  CHECK(pairs.count({"A/v0", "A/v7"}) == 1);
  CHECK(pairs.count({"C/v0", "C/v39"}) == 1);
  CHECK(pairs.count({"A/v7", "B/v7"}) == 1);
  CHECK(pairs.count({"B/v12", "C/v12"}) == 1);
  CHECK(pairs.count({"A/v7", "A/v8"}) == 0);  // two non-reference variants
  CHECK(pairs.count({"A/v7", "B/v8"}) == 0);  // another foot of another variant
  // the reference is the first variant in run order (config order), not the smallest name
  std::vector<RunRow> runs;
  for (int t = 0; t < 2; ++t)
    for (int v = 0; v < 40; ++v) runs.push_back(synth::run_row(t, "hills", "A", "z" + std::to_string(39 - v), "completed"));
  auto p2 = pairs_of(compare_pairs(runs, 0.05));
  CHECK(p2.size() == 39);
  CHECK(p2.count({"A/z0", "A/z39"}) == 1);
  CHECK(p2.count({"A/z1", "A/z39"}) == 1);
}

TEST_CASE("compare_pairs: 1000 variants give a linear number of rows", "[eval][summary]") {
  std::vector<ComparisonRow> rows = compare_pairs(batch(2, {"A"}, 1000), 0.05);
  CHECK(rows.size() == 2 * 999);  // hills and all, 999 variants against v0 (was 999 000)
}

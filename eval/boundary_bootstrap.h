// boundary_bootstrap.h: the paired bootstrap of d50 differences, shared by the comparisons of
// boundary.cpp (internal to eval/).
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "boundary.h"

namespace hop {
namespace boundary_detail {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One paired terrain: the two runs' trials.
struct Pair {
  Trial a, b;
};

struct BootstrapResult {
  double low = kNaN, high = kNaN;
  int kept = 0;
  bool too_many_dropped = false;
};

// The two fits and the bootstrap of one paired comparison; `note` gets prefix_a/prefix_b notes of
// degenerate fits or the bootstrap note.
struct PairedResult {
  double d50_a = kNaN, d50_b = kNaN, diff = kNaN;
  BootstrapResult boot;
  std::string note;
};

/// Appends note n to a ';'-separated note cell (nothing for an empty n).
void add_note(std::string& note, const std::string& n);

/// One seed per output row, from the base seed and the row's names.
std::uint64_t row_seed(std::uint64_t base, const std::string& key);

/// The fits of both sides of the paired terrains and, when both have a d50, the bootstrap interval
/// of their difference; degenerate fits give notes with prefix_a / prefix_b.
PairedResult paired_comparison(const std::vector<Pair>& pairs, const BoundaryParams& p, std::uint64_t seed,
                               const std::string& prefix_a, const std::string& prefix_b);

}  // namespace boundary_detail
}  // namespace hop

// cmaes.h: CMA-ES (Hansen's (mu/mu_w, lambda) evolution strategy with cumulative step-size adaptation
// and the rank-one and rank-mu covariance updates) in the unit box [0, 1]^n, as an ask/tell
// generator: ask() gives a generation of lambda candidates, tell() their objective values.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "util/rng.h"

namespace hop {

/// The default population of CMA-ES in n dimensions: 4 + floor(3 ln n).
int cmaes_default_population(int n);

class CmaEs {
 public:
  /// A search from `mean` (unit coordinates, clamped into [0, 1]) with step size `sigma` (a share of
  /// the box) and `lambda` candidates per generation (>= 2), drawing from its own SplitMix64(seed).
  CmaEs(const std::vector<double>& mean, double sigma, int lambda, std::uint64_t seed);

  /// The next generation: lambda points inside the box. A draw outside the box is drawn again (at
  /// most kMaxRedraws times, then clamped into the box): the bounds rule of the search.
  std::vector<std::vector<double>> ask();
  /// The objective values of the last ask(), one per candidate in its order; updates the mean, the
  /// evolution paths, the covariance and the step size.
  void tell(const std::vector<double>& objective);

  int lambda() const { return lambda_; }
  int generation() const { return generation_; }
  double sigma() const { return sigma_; }
  /// The largest standard deviation of the search distribution along any axis, in unit coordinates.
  double largest_step() const;
  const Eigen::VectorXd& mean() const { return mean_; }

  static constexpr int kMaxRedraws = 100;

 private:
  void decompose();

  int n_, lambda_, mu_, generation_ = 0;
  Eigen::VectorXd weights_;
  double mu_eff_, c_sigma_, d_sigma_, c_c_, c_1_, c_mu_, chi_n_;
  Eigen::VectorXd mean_, p_sigma_, p_c_;
  Eigen::MatrixXd C_, B_, inv_sqrt_C_;
  Eigen::VectorXd D_;
  double sigma_;
  std::vector<Eigen::VectorXd> drawn_;  // the last generation's points
  SplitMix64 rng_;
};

}  // namespace hop

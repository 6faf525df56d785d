// cmaes.cpp: CMA-ES after Hansen, "The CMA Evolution Strategy: A Tutorial" (2016), with its default
// strategy parameters; the bounds by redrawing.
#include "tune/cmaes.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace hop {

int cmaes_default_population(int n) { return 4 + static_cast<int>(std::floor(3.0 * std::log(static_cast<double>(n)))); }

CmaEs::CmaEs(const std::vector<double>& mean, double sigma, int lambda, std::uint64_t seed)
    : n_(static_cast<int>(mean.size())), lambda_(lambda), sigma_(sigma), rng_(seed) {
  if (n_ < 1 || lambda_ < 2 || !(sigma_ > 0)) throw std::invalid_argument("CMA-ES: n >= 1, lambda >= 2, sigma > 0");
  mu_ = lambda_ / 2;
  weights_.resize(mu_);
  for (int i = 0; i < mu_; ++i) weights_[i] = std::log((lambda_ + 1) / 2.0) - std::log(i + 1.0);
  weights_ /= weights_.sum();
  mu_eff_ = 1.0 / weights_.squaredNorm();
  const double n = n_;
  c_sigma_ = (mu_eff_ + 2) / (n + mu_eff_ + 5);
  d_sigma_ = 1 + 2 * std::max(0.0, std::sqrt((mu_eff_ - 1) / (n + 1)) - 1) + c_sigma_;
  c_c_ = (4 + mu_eff_ / n) / (n + 4 + 2 * mu_eff_ / n);
  c_1_ = 2 / ((n + 1.3) * (n + 1.3) + mu_eff_);
  c_mu_ = std::min(1 - c_1_, 2 * (mu_eff_ - 2 + 1 / mu_eff_) / ((n + 2) * (n + 2) + mu_eff_));
  chi_n_ = std::sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n));
  mean_.resize(n_);
  for (int i = 0; i < n_; ++i) mean_[i] = std::clamp(mean[static_cast<std::size_t>(i)], 0.0, 1.0);
  p_sigma_ = Eigen::VectorXd::Zero(n_);
  p_c_ = Eigen::VectorXd::Zero(n_);
  C_ = Eigen::MatrixXd::Identity(n_, n_);
  decompose();
}

void CmaEs::decompose() {
  C_ = (C_ + C_.transpose()) / 2;  // symmetric to the last bit, whatever the rounding of the update
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C_);
  B_ = eig.eigenvectors();
  D_ = eig.eigenvalues().cwiseMax(1e-300).cwiseSqrt();
  inv_sqrt_C_ = B_ * D_.cwiseInverse().asDiagonal() * B_.transpose();
}

double CmaEs::largest_step() const { return sigma_ * std::sqrt(C_.diagonal().maxCoeff()); }

std::vector<std::vector<double>> CmaEs::ask() {
  drawn_.assign(static_cast<std::size_t>(lambda_), Eigen::VectorXd(n_));
  std::vector<std::vector<double>> out;
  for (Eigen::VectorXd& x : drawn_) {
    for (int attempt = 0;; ++attempt) {
      Eigen::VectorXd z(n_);
      for (int i = 0; i < n_; ++i) z[i] = rng_.normal();
      x = mean_ + sigma_ * (B_ * D_.asDiagonal() * z);
      if ((x.array() >= 0).all() && (x.array() <= 1).all()) break;
      if (attempt + 1 >= kMaxRedraws) {
        x = x.cwiseMax(0.0).cwiseMin(1.0);
        break;
      }
    }
    out.emplace_back(x.data(), x.data() + n_);
  }
  return out;
}

void CmaEs::tell(const std::vector<double>& objective) {
  if (objective.size() != drawn_.size()) throw std::invalid_argument("CMA-ES: one objective value per candidate");
  std::vector<int> order(drawn_.size());
  std::iota(order.begin(), order.end(), 0);
  // ties keep the candidates' order: the same values, the same update
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return objective[a] < objective[b]; });
  const Eigen::VectorXd old = mean_;
  Eigen::MatrixXd y(n_, mu_);
  for (int i = 0; i < mu_; ++i) y.col(i) = (drawn_[static_cast<std::size_t>(order[i])] - old) / sigma_;
  const Eigen::VectorXd y_w = y * weights_;
  mean_ = old + sigma_ * y_w;
  ++generation_;
  p_sigma_ = (1 - c_sigma_) * p_sigma_ + std::sqrt(c_sigma_ * (2 - c_sigma_) * mu_eff_) * (inv_sqrt_C_ * y_w);
  const double norm = p_sigma_.norm() / std::sqrt(1 - std::pow(1 - c_sigma_, 2.0 * generation_));
  const bool h_sigma = norm < (1.4 + 2.0 / (n_ + 1)) * chi_n_;
  p_c_ = (1 - c_c_) * p_c_ + (h_sigma ? std::sqrt(c_c_ * (2 - c_c_) * mu_eff_) : 0.0) * y_w;
  const double lost = h_sigma ? 0.0 : c_1_ * c_c_ * (2 - c_c_);  // the rank-one variance h_sigma left out
  C_ = (1 - c_1_ - c_mu_ + lost) * C_ + c_1_ * (p_c_ * p_c_.transpose()) +
       c_mu_ * (y * weights_.asDiagonal() * y.transpose());
  sigma_ *= std::exp((c_sigma_ / d_sigma_) * (p_sigma_.norm() / chi_n_ - 1));
  sigma_ = std::min(sigma_, 1.0);  // the box is 1 wide: a larger step only draws outside it
  decompose();
}

}  // namespace hop

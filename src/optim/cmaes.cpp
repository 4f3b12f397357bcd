// (mu/mu_w, lambda)-CMA-ES after N. Hansen, "The CMA Evolution Strategy: A Tutorial" (2016).
// The search runs in box coordinates u = (x - lower) / range, so that sigma_fraction is the same
// fraction of every variable's range (the tutorial's advice to scale variables alike), and it may
// restart at its best point when the best stops improving (restart_generations).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "gaitswarm/common/config.hpp"
#include "gaitswarm/common/log.hpp"
#include "gaitswarm/common/rng.hpp"
#include "gaitswarm/optim/algorithms.hpp"
#include "optim/init_box.hpp"

namespace gaitswarm::optim {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

class Cmaes final : public Optimizer {
 public:
  Cmaes(const CmaesParams& p, const SearchBox& box, const SearchBox& init_box, std::uint64_t seed)
      : box_(box), rng_(seed) {
    box_.validate();
    check_init_box(box_, init_box, "cmaes");
    n_ = static_cast<Eigen::Index>(box_.dimension());
    const double nd = static_cast<double>(n_);
    lambda_ = p.lambda > 0 ? p.lambda : 4 + static_cast<int>(std::floor(3.0 * std::log(nd)));
    lambda_ = std::max(lambda_, 2);
    mu_ = lambda_ / 2;
    weights_.resize(mu_);
    for (int i = 0; i < mu_; ++i) weights_[i] = std::log(mu_ + 0.5) - std::log(i + 1.0);
    weights_ /= weights_.sum();
    mueff_ = 1.0 / weights_.squaredNorm();
    cc_ = (4.0 + mueff_ / nd) / (nd + 4.0 + 2.0 * mueff_ / nd);
    cs_ = (mueff_ + 2.0) / (nd + mueff_ + 5.0);
    c1_ = 2.0 / ((nd + 1.3) * (nd + 1.3) + mueff_);
    cmu_ = std::min(1.0 - c1_, 2.0 * (mueff_ - 2.0 + 1.0 / mueff_) / ((nd + 2.0) * (nd + 2.0) + mueff_));
    damps_ = 1.0 + 2.0 * std::max(0.0, std::sqrt((mueff_ - 1.0) / (nd + 1.0)) - 1.0) + cs_;
    chin_ = std::sqrt(nd) * (1.0 - 1.0 / (4.0 * nd) + 1.0 / (21.0 * nd * nd));
    mean_.resize(n_);
    scale_.resize(n_);
    for (Eigen::Index d = 0; d < n_; ++d) {
      const auto u = static_cast<std::size_t>(d);
      scale_[d] = box_.range(u) > 0 ? box_.range(u) : 1.0;
      mean_[d] = (rng_.uniform(init_box.lower[u], init_box.upper[u]) - box_.lower[u]) / scale_[d];
    }
    sigma0_ = p.sigma_fraction;
    restart_generations_ = p.restart_generations;
    restart_sigma_factor_ = p.restart_sigma_factor;
    reset_distribution();
  }

  std::string name() const override { return "cmaes"; }
  bool done() const override { return !(sigma_ > 1e-300) || !std::isfinite(sigma_); }

  std::vector<Point> ask() override {
    if (!pending_.empty()) throw std::logic_error("cmaes: ask without tell");
    VectorXd z(n_);
    for (int k = 0; k < lambda_; ++k) {
      for (Eigen::Index d = 0; d < n_; ++d) z[d] = rng_.normal();
      VectorXd u = (mean_ + sigma_ * (b_ * dd_.cwiseProduct(z))).cwiseMax(0.0).cwiseMin(1.0);
      Point pt(static_cast<std::size_t>(n_));
      for (Eigen::Index d = 0; d < n_; ++d) {
        const auto i = static_cast<std::size_t>(d);
        pt[i] = std::clamp(box_.lower[i] + scale_[d] * u[d], box_.lower[i], box_.upper[i]);
      }
      pending_u_.push_back(std::move(u));
      pending_.push_back(std::move(pt));
    }
    return pending_;
  }

  void tell(std::span<const double> costs) override {
    if (costs.size() != pending_.size()) throw std::logic_error("cmaes: tell size mismatch");
    std::vector<std::size_t> order(costs.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return costs[a] < costs[b]; });
    const std::size_t first = order.front();
    if (std::isfinite(costs[first]) && (!have_best_ || costs[first] < best_cost_)) {
      have_best_ = true;
      best_cost_ = costs[first];
      best_u_ = pending_u_[first];
      stalled_ = 0;
    } else {
      ++stalled_;
    }
    const VectorXd old = mean_;
    MatrixXd y(n_, mu_);
    for (int i = 0; i < mu_; ++i) y.col(i) = (pending_u_[order[static_cast<std::size_t>(i)]] - old) / sigma_;
    const VectorXd yw = y * weights_;
    mean_ = old + sigma_ * yw;
    ++generation_;
    const double nd = static_cast<double>(n_);
    ps_ = (1.0 - cs_) * ps_ + std::sqrt(cs_ * (2.0 - cs_) * mueff_) * (invsqrt_c_ * yw);
    const double psn = ps_.norm() / std::sqrt(1.0 - std::pow(1.0 - cs_, 2.0 * generation_)) / chin_;
    const double hsig = psn < 1.4 + 2.0 / (nd + 1.0) ? 1.0 : 0.0;
    pc_ = (1.0 - cc_) * pc_ + hsig * std::sqrt(cc_ * (2.0 - cc_) * mueff_) * yw;
    MatrixXd rank_mu = y * weights_.asDiagonal() * y.transpose();
    c_ = (1.0 - c1_ - cmu_) * c_ + c1_ * (pc_ * pc_.transpose() + (1.0 - hsig) * cc_ * (2.0 - cc_) * c_) +
         cmu_ * rank_mu;
    sigma_ *= std::exp((cs_ / damps_) * (ps_.norm() / chin_ - 1.0));
    sigma_ = std::min(sigma_, 1e6);
    c_ = 0.5 * (c_ + c_.transpose().eval());
    Eigen::SelfAdjointEigenSolver<MatrixXd> es(c_);
    if (es.info() == Eigen::Success) {
      b_ = es.eigenvectors();
      dd_ = es.eigenvalues().cwiseMax(1e-300).cwiseSqrt();
      invsqrt_c_ = b_ * dd_.cwiseInverse().asDiagonal() * b_.transpose();
    }
    pending_.clear();
    pending_u_.clear();
    if (restart_generations_ > 0 && stalled_ >= restart_generations_ && have_best_) {
      mean_ = best_u_;
      sigma0_ *= restart_sigma_factor_;
      reset_distribution();
      stalled_ = 0;
      logger("cmaes")->info("restart {} at the best point (cost {:.4g}) after {} generations without a new best, sigma {:.3g} of each range",
                            ++restarts_, best_cost_, restart_generations_, sigma0_);
    }
  }

 private:
  /// The initial step size, an identity covariance and empty paths.
  void reset_distribution() {
    sigma_ = sigma0_;
    generation_ = 0;
    pc_ = VectorXd::Zero(n_);
    ps_ = VectorXd::Zero(n_);
    b_ = MatrixXd::Identity(n_, n_);
    dd_ = VectorXd::Ones(n_);
    c_ = MatrixXd::Identity(n_, n_);
    invsqrt_c_ = MatrixXd::Identity(n_, n_);
  }

  SearchBox box_;
  Rng rng_;
  Eigen::Index n_ = 0;
  int lambda_ = 0;
  int mu_ = 0;
  VectorXd weights_;
  double mueff_ = 0, cc_ = 0, cs_ = 0, c1_ = 0, cmu_ = 0, damps_ = 0, chin_ = 0;
  VectorXd mean_, pc_, ps_, dd_, scale_;  // mean_ and the paths in box coordinates
  MatrixXd b_, c_, invsqrt_c_;
  double sigma_ = 0, sigma0_ = 0, restart_sigma_factor_ = 1.0;
  double generation_ = 0;
  int restart_generations_ = 0, stalled_ = 0, restarts_ = 0;
  bool have_best_ = false;
  double best_cost_ = 0;
  VectorXd best_u_;
  std::vector<Point> pending_;
  std::vector<VectorXd> pending_u_;
};

}  // namespace

std::unique_ptr<Optimizer> make_cmaes(const CmaesParams& p, const SearchBox& box,
                                      const SearchBox& init_box, std::uint64_t seed) {
  return std::make_unique<Cmaes>(p, box, init_box, seed);
}

}  // namespace gaitswarm::optim

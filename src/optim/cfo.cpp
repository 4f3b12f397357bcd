// Central force optimisation, deterministic (R. A. Formato, "Central force optimization: a new
// metaheuristic with applications in applied electromagnetics", PIER 77, 2007), with the paper's
// alpha = beta = 0.3 and the gamma sweep 0 : 0.1 : 1 of the initial probe distribution.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gaitswarm/common/config.hpp"
#include "gaitswarm/optim/algorithms.hpp"
#include "optim/init_box.hpp"

namespace gaitswarm::optim {

namespace {

class Cfo final : public Optimizer {
 public:
  Cfo(const CfoParams& p, const SearchBox& box, const SearchBox& init_box, std::int64_t max_evaluations)
      : p_(p), box_(box), init_(init_box) {
    box_.validate();
    check_init_box(box_, init_, "cfo");
    if (p.probes_per_dimension < 2 || p.gamma_step <= 0 || p.gamma_stop < p.gamma_start) {
      throw std::invalid_argument("cfo: bad params");
    }
    const std::size_t n = box_.dimension();
    probes_ = n * static_cast<std::size_t>(p.probes_per_dimension);
    gammas_ = static_cast<int>(std::floor((p.gamma_stop - p.gamma_start) / p.gamma_step + 1e-9)) + 1;
    const auto per_run = max_evaluations / gammas_ / static_cast<std::int64_t>(probes_);
    steps_per_run_ = std::max<std::int64_t>(1, per_run);
    start_run();
  }

  std::string name() const override { return "cfo"; }
  bool done() const override { return run_ >= gammas_; }

  std::vector<Point> ask() override {
    if (pending_) throw std::logic_error("cfo: ask without tell");
    if (done()) return {};
    if (step_ > 0) move_probes();
    pending_ = true;
    return r_;
  }

  void tell(std::span<const double> costs) override {
    if (!pending_ || costs.size() != r_.size()) throw std::logic_error("cfo: tell size mismatch");
    // CFO maximises a "mass" M; our cost is minimised, so M = -cost.
    for (std::size_t i = 0; i < costs.size(); ++i) m_[i] = -costs[i];
    pending_ = false;
    if (++step_ >= steps_per_run_) {
      ++run_;
      if (!done()) start_run();
    }
  }

 private:
  void start_run() {
    const double gamma = std::min(p_.gamma_stop, p_.gamma_start + p_.gamma_step * run_);
    const std::size_t n = box_.dimension();
    const auto ppd = static_cast<std::size_t>(p_.probes_per_dimension);
    // Formato's initial probe distribution, over the initialisation box: for each axis i, ppd
    // probes evenly along a line parallel to axis i through the point gamma of the box's diagonal.
    r_.assign(probes_, Point(n));
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < ppd; ++k) {
        Point& x = r_[i * ppd + k];
        for (std::size_t d = 0; d < n; ++d) x[d] = init_.lower[d] + gamma * (init_.upper[d] - init_.lower[d]);
        x[i] = init_.lower[i] + (init_.upper[i] - init_.lower[i]) * static_cast<double>(k) / static_cast<double>(ppd - 1);
      }
    }
    a_.assign(probes_, Point(n, 0.0));
    m_.assign(probes_, 0.0);
    frep_ = 0.5;
    step_ = 0;
  }

  void move_probes() {
    const std::size_t n = box_.dimension();
    for (std::size_t p = 0; p < probes_; ++p) {
      std::fill(a_[p].begin(), a_[p].end(), 0.0);
      for (std::size_t k = 0; k < probes_; ++k) {
        const double dm = m_[k] - m_[p];
        if (k == p || !(dm > 0.0)) continue;
        double dist2 = 0.0;
        for (std::size_t d = 0; d < n; ++d) dist2 += (r_[k][d] - r_[p][d]) * (r_[k][d] - r_[p][d]);
        const double dist = std::sqrt(dist2);
        if (!(dist > 0.0)) continue;
        const double f = p_.g * std::pow(dm, p_.alpha) / std::pow(dist, p_.beta);
        for (std::size_t d = 0; d < n; ++d) a_[p][d] += f * (r_[k][d] - r_[p][d]);
      }
    }
    for (std::size_t p = 0; p < probes_; ++p) {
      for (std::size_t d = 0; d < n; ++d) {
        const double old = r_[p][d];
        double x = old + 0.5 * a_[p][d];  // dt = 1
        if (x < box_.lower[d]) x = box_.lower[d] + frep_ * (old - box_.lower[d]);
        if (x > box_.upper[d]) x = box_.upper[d] - frep_ * (box_.upper[d] - old);
        r_[p][d] = std::clamp(x, box_.lower[d], box_.upper[d]);
      }
    }
    frep_ += 0.005;
    if (frep_ > 1.0) frep_ = 0.05;
  }

  CfoParams p_;
  SearchBox box_, init_;
  std::size_t probes_ = 0;
  int gammas_ = 1;
  int run_ = 0;
  std::int64_t steps_per_run_ = 1;
  std::int64_t step_ = 0;
  std::vector<Point> r_, a_;
  std::vector<double> m_;
  double frep_ = 0.5;
  bool pending_ = false;
};

}  // namespace

std::unique_ptr<Optimizer> make_cfo(const CfoParams& p, const SearchBox& box, const SearchBox& init_box,
                                    std::int64_t max_evaluations) {
  return std::make_unique<Cfo>(p, box, init_box, max_evaluations);
}

}  // namespace gaitswarm::optim

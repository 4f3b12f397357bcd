// Canonical gbest PSO with constriction (Eqs. 19-20 of Tao et al. 2021 with chi).
#include <algorithm>
#include <stdexcept>

#include "gaitswarm/common/config.hpp"
#include "gaitswarm/common/rng.hpp"
#include "gaitswarm/optim/algorithms.hpp"
#include "optim/init_box.hpp"

namespace gaitswarm::optim {

namespace {

class CanonicalPso final : public Optimizer {
 public:
  CanonicalPso(const PsoParams& p, const SearchBox& box, const SearchBox& init_box,
               std::uint64_t seed)
      : p_(p), box_(box), rng_(seed) {
    box_.validate();
    check_init_box(box_, init_box, "pso");
    if (p.swarm_size < 1 || !(p.vmax_fraction > 0.0)) throw std::invalid_argument("pso: bad params");
    const std::size_t n = box_.dimension();
    x_.resize(static_cast<std::size_t>(p.swarm_size));
    v_.resize(x_.size());
    for (std::size_t i = 0; i < x_.size(); ++i) {
      x_[i].resize(n);
      v_[i].resize(n);
      for (std::size_t d = 0; d < n; ++d) x_[i][d] = rng_.uniform(init_box.lower[d], init_box.upper[d]);
      for (std::size_t d = 0; d < n; ++d) {
        const double vmax = p.vmax_fraction * box_.range(d);
        v_[i][d] = rng_.uniform(-vmax, vmax);
      }
    }
    pbest_ = x_;
    pbest_cost_.assign(x_.size(), pso::kUnevaluated);
  }

  std::string name() const override { return "pso"; }
  bool done() const override { return false; }

  std::vector<Point> ask() override {
    if (!pending_.empty()) throw std::logic_error("pso: ask without tell");
    if (first_) {
      for (std::size_t i = 0; i < x_.size(); ++i) pending_.push_back(i);
    } else {
      // Every particle outside the box: keep flying (they are pulled back), with a guard.
      for (int tries = 0; pending_.empty() && tries < 10000; ++tries) {
        for (std::size_t i = 0; i < x_.size(); ++i) {
          if (move(i)) pending_.push_back(i);
        }
      }
    }
    std::vector<Point> out;
    for (std::size_t i : pending_) out.push_back(x_[i]);
    return out;
  }

  void tell(std::span<const double> costs) override {
    if (costs.size() != pending_.size()) throw std::logic_error("pso: tell size mismatch");
    for (std::size_t k = 0; k < costs.size(); ++k) {
      const std::size_t i = pending_[k];
      if (costs[k] < pbest_cost_[i]) {
        pbest_cost_[i] = costs[k];
        pbest_[i] = x_[i];
        if (costs[k] < gbest_cost_) {
          gbest_cost_ = costs[k];
          gbest_ = x_[i];
        }
      }
    }
    pending_.clear();
    first_ = false;
  }

 private:
  bool move(std::size_t i) {
    Point& x = x_[i];
    Point& v = v_[i];
    for (std::size_t d = 0; d < x.size(); ++d) {
      const double vmax = p_.vmax_fraction * box_.range(d);
      const double r1 = rng_.uniform();
      const double r2 = rng_.uniform();
      double nv = p_.chi * v[d] + p_.c1 * r1 * (pbest_[i][d] - x[d]);
      if (!gbest_.empty()) nv += p_.c2 * r2 * (gbest_[d] - x[d]);
      v[d] = std::clamp(nv, -vmax, vmax);
      x[d] += v[d];
    }
    return box_.contains(x);
  }

  PsoParams p_;
  SearchBox box_;
  Rng rng_;
  std::vector<Point> x_, v_, pbest_;
  std::vector<double> pbest_cost_;
  Point gbest_;
  double gbest_cost_ = pso::kUnevaluated;
  std::vector<std::size_t> pending_;
  bool first_ = true;
};

}  // namespace

std::unique_ptr<Optimizer> make_pso(const PsoParams& p, const SearchBox& box,
                                    const SearchBox& init_box, std::uint64_t seed) {
  return std::make_unique<CanonicalPso>(p, box, init_box, seed);
}

}  // namespace gaitswarm::optim

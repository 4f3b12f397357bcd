// The paper's standard binary-coded GA (Tao et al. 2021, experiments: Np = 40, Pc = 0.7,
// Pm = 0.05).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>

#include "gaitswarm/common/config.hpp"
#include "gaitswarm/common/rng.hpp"
#include "gaitswarm/optim/algorithms.hpp"
#include "optim/init_box.hpp"

namespace gaitswarm::optim {

namespace {

using Genome = std::vector<std::uint8_t>;

class BinaryGa final : public Optimizer {
 public:
  BinaryGa(const GaParams& p, const SearchBox& box, const SearchBox& init_box, std::uint64_t seed)
      : p_(p), box_(box), rng_(seed) {
    box_.validate();
    check_init_box(box_, init_box, "ga");
    if (p.population < 2 || p.bits_per_variable < 2 || p.bits_per_variable > 30 || p.elites < 0 ||
        p.elites >= p.population || p.crossover < 0 || p.crossover > 1 || p.mutation < 0 ||
        p.mutation > 1) {
      throw std::invalid_argument("ga: bad params");
    }
    const std::size_t len = box_.dimension() * static_cast<std::size_t>(p.bits_per_variable);
    pop_.resize(static_cast<std::size_t>(p.population));
    // The first population: uniform points of the initialisation box, each on the nearest level
    // of the coding (over the whole box, uniform random bits).
    for (Genome& g : pop_) {
      g.resize(len);
      Point x(box_.dimension());
      for (std::size_t d = 0; d < x.size(); ++d)
        x[d] = init_box.lower[d] + (init_box.upper[d] - init_box.lower[d]) * rng_.uniform();
      encode(x, g);
    }
    cost_.assign(pop_.size(), pso::kUnevaluated);
  }

  std::string name() const override { return "ga"; }
  bool done() const override { return false; }

  std::vector<Point> ask() override {
    if (!pending_.empty()) throw std::logic_error("ga: ask without tell");
    if (!first_) breed();
    std::vector<Point> out;
    for (std::size_t i = 0; i < pop_.size(); ++i) {
      if (!(cost_[i] < pso::kUnevaluated)) {
        pending_.push_back(i);
        out.push_back(decode(pop_[i]));
      }
    }
    return out;
  }

  void tell(std::span<const double> costs) override {
    if (costs.size() != pending_.size()) throw std::logic_error("ga: tell size mismatch");
    for (std::size_t k = 0; k < costs.size(); ++k) cost_[pending_[k]] = costs[k];
    pending_.clear();
    first_ = false;
  }

 private:
  void encode(const Point& x, Genome& g) const {
    const auto bits = static_cast<std::size_t>(p_.bits_per_variable);
    const double top = static_cast<double>((std::uint64_t{1} << bits) - 1);
    for (std::size_t d = 0; d < x.size(); ++d) {
      const double u = std::clamp((x[d] - box_.lower[d]) / box_.range(d), 0.0, 1.0);
      const auto k = static_cast<std::uint64_t>(std::llround(u * top));
      for (std::size_t b = 0; b < bits; ++b) g[d * bits + b] = static_cast<std::uint8_t>((k >> (bits - 1 - b)) & 1u);
    }
  }

  Point decode(const Genome& g) const {
    const auto bits = static_cast<std::size_t>(p_.bits_per_variable);
    const double top = static_cast<double>((std::uint64_t{1} << bits) - 1);
    Point x(box_.dimension());
    for (std::size_t d = 0; d < x.size(); ++d) {
      std::uint64_t k = 0;
      for (std::size_t b = 0; b < bits; ++b) k = (k << 1) | g[d * bits + b];
      x[d] = box_.lower[d] + box_.range(d) * static_cast<double>(k) / top;
    }
    return x;
  }

  std::size_t tournament() {
    const std::size_t a = rng_.below(pop_.size());
    const std::size_t b = rng_.below(pop_.size());
    return cost_[b] < cost_[a] ? b : a;
  }

  void mutate(Genome& g) {
    for (auto& bit : g) {
      if (rng_.uniform() < p_.mutation) bit ^= 1u;
    }
  }

  void breed() {
    std::vector<std::size_t> order(pop_.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return cost_[a] < cost_[b]; });
    std::vector<Genome> next;
    std::vector<double> next_cost;
    for (int e = 0; e < p_.elites; ++e) {
      next.push_back(pop_[order[static_cast<std::size_t>(e)]]);
      next_cost.push_back(cost_[order[static_cast<std::size_t>(e)]]);
    }
    while (next.size() < pop_.size()) {
      Genome a = pop_[tournament()];
      Genome b = pop_[tournament()];
      if (rng_.uniform() < p_.crossover) {
        const std::size_t cut = 1 + rng_.below(a.size() - 1);
        std::swap_ranges(a.begin() + static_cast<std::ptrdiff_t>(cut), a.end(),
                         b.begin() + static_cast<std::ptrdiff_t>(cut));
      }
      mutate(a);
      mutate(b);
      next.push_back(std::move(a));
      next_cost.push_back(pso::kUnevaluated);
      if (next.size() < pop_.size()) {
        next.push_back(std::move(b));
        next_cost.push_back(pso::kUnevaluated);
      }
    }
    pop_ = std::move(next);
    cost_ = std::move(next_cost);
  }

  GaParams p_;
  SearchBox box_;
  Rng rng_;
  std::vector<Genome> pop_;
  std::vector<double> cost_;
  std::vector<std::size_t> pending_;
  bool first_ = true;
};

}  // namespace

std::unique_ptr<Optimizer> make_ga(const GaParams& p, const SearchBox& box, const SearchBox& init_box,
                                   std::uint64_t seed) {
  return std::make_unique<BinaryGa>(p, box, init_box, seed);
}

}  // namespace gaitswarm::optim

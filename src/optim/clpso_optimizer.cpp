// Ask-tell adapter of the single-process PCLPSO engine.
#include "gaitswarm/optim/make_optimizer.hpp"

namespace gaitswarm::optim {

namespace {

class ClpsoOptimizer final : public Optimizer {
 public:
  ClpsoOptimizer(const pso::SwarmConfig& c, std::uint64_t seed, std::string name)
      : engine_(c, seed), name_(std::move(name)) {}
  std::string name() const override { return name_; }
  std::vector<Point> ask() override { return engine_.ask(); }
  void tell(std::span<const double> costs) override { engine_.tell(costs); }
  bool done() const override { return engine_.done(); }

 private:
  pso::PclpsoEngine engine_;
  std::string name_;
};

}  // namespace

std::unique_ptr<Optimizer> make_clpso(const pso::SwarmConfig& c, std::uint64_t seed,
                                      std::string name) {
  return std::make_unique<ClpsoOptimizer>(c, seed, std::move(name));
}

}  // namespace gaitswarm::optim

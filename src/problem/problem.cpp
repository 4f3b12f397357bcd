#include "gaitswarm/problem/problem.hpp"

#include <exception>

#include "gaitswarm/pso/benchmark_functions.hpp"

namespace gaitswarm::problem {

std::vector<std::string> default_names(std::size_t dimension) {
  std::vector<std::string> names;
  for (std::size_t d = 0; d < dimension; ++d) {
    std::string n = std::to_string(d);
    n.insert(n.begin(), 'x');  // (not "x" + ...: GCC 12 -Wrestrict false positive)
    names.push_back(std::move(n));
  }
  return names;
}

std::optional<Description> describe_benchmark(const TrainConfig& config) noexcept {
  try {
    const auto& o = config.run.objective;
    if (o.is_gait()) return std::nullopt;
    const pso::BenchmarkFunction f(pso::parse_function_kind(o.function), static_cast<std::size_t>(o.dimension),
                                   o.rotated, o.rotation_seed);
    return Description{f.box(), f.init_box(), default_names(f.dimension()), std::nullopt, nullptr};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace gaitswarm::problem

// The initialisation box every optimiser starts in (include/gaitswarm/optim/algorithms.hpp).
#pragma once

#include <stdexcept>
#include <string>

#include "gaitswarm/pso/types.hpp"

namespace gaitswarm::optim {

/// Throws std::invalid_argument unless `init` is a valid box of `box`'s dimension inside `box`.
inline void check_init_box(const pso::SearchBox& box, const pso::SearchBox& init, const std::string& who) {
  init.validate();
  if (init.dimension() != box.dimension()) throw std::invalid_argument(who + ": init box of the wrong dimension");
  for (std::size_t d = 0; d < box.dimension(); ++d)
    if (init.lower[d] < box.lower[d] || init.upper[d] > box.upper[d])
      throw std::invalid_argument(who + ": init box outside the search box");
}

}  // namespace gaitswarm::optim

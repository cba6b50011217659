// brain_matrices.hpp (internal): the matrices of a brain that the replay stores and the brain
// panel draws, for the brains that have them.
#pragma once

#include <Eigen/Core>
#include <array>

#include "playful/control/dep.hpp"
#include "playful/control/homeokinesis.hpp"

namespace playful::sim {

/// A brain's two matrices: C and A of homeokinesis, C and M of DEP; null for another brain.
struct BrainMatrices {
  std::array<const Eigen::MatrixXd*, 2> m{nullptr, nullptr};  ///< C first, then A or M
  std::array<const char*, 2> names{"C", "A"};                 ///< their names
};

/// the matrices of `c` (they stay valid while the brain does)
inline BrainMatrices brain_matrices(const control::Controller& c) {
  BrainMatrices b;
  if (const auto* h = dynamic_cast<const control::Homeokinesis*>(&c)) {
    b.m = {&h->C(), &h->A()};
  } else if (const auto* d = dynamic_cast<const control::Dep*>(&c)) {
    b.m = {&d->C(), &d->M()};
    b.names[1] = "M";
  }
  return b;
}

}  // namespace playful::sim

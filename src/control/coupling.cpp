#include "playful/control/coupling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace playful::control {

MotorCoupling::MotorCoupling(std::vector<std::size_t> perm, double threshold)
    : perm_(std::move(perm)), threshold_(threshold) {
  if (perm_.empty()) throw std::invalid_argument("motor coupling: no motors");
  for (std::size_t i = 0; i < perm_.size(); ++i)
    if (perm_[i] >= perm_.size())
      throw std::invalid_argument("motor coupling: motor " + std::to_string(i) + " copies motor " +
                                  std::to_string(perm_[i]) + " of " + std::to_string(perm_.size()));
  if (!(threshold_ >= 0))
    throw std::invalid_argument("motor coupling: threshold " + std::to_string(threshold_) +
                                " is negative");
}

MotorCoupling MotorCoupling::shift(std::size_t m, long shift, double threshold) {
  // (i + shift) mod m, for a shift of either sign
  std::vector<std::size_t> perm(m);
  const long size = static_cast<long>(m);
  for (long i = 0; i < size; ++i)
    perm[static_cast<std::size_t>(i)] =
        static_cast<std::size_t>(((i + shift) % size + size) % size);
  return MotorCoupling(std::move(perm), threshold);
}

void MotorCoupling::targets(std::span<const double> y, std::span<double> target) const {
  if (y.size() != perm_.size() || target.size() != perm_.size())
    throw std::invalid_argument("motor coupling: " + std::to_string(y.size()) + " commands and " +
                                std::to_string(target.size()) + " targets for " +
                                std::to_string(perm_.size()) + " motors");
  // pulled towards the source's command only when it is decided enough
  for (std::size_t i = 0; i < perm_.size(); ++i) {
    const double source = y[perm_[i]];
    const double t = std::abs(source) >= threshold_ ? source : y[i];
    target[i] = std::clamp(t, -0.95, 0.95);
  }
}

}  // namespace playful::control

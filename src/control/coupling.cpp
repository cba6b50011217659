#include "playful/control/coupling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace playful::control {

MotorCoupling::MotorCoupling(std::vector<std::size_t> perm, double threshold, int delay,
                             double sign)
    : perm_(std::move(perm)), threshold_(threshold), delay_(delay), sign_(sign) {
  if (perm_.empty()) throw std::invalid_argument("motor coupling: no motors");
  for (std::size_t i = 0; i < perm_.size(); ++i)
    if (perm_[i] >= perm_.size())
      throw std::invalid_argument("motor coupling: motor " + std::to_string(i) + " copies motor " +
                                  std::to_string(perm_[i]) + " of " + std::to_string(perm_.size()));
  if (!(threshold_ >= 0))
    throw std::invalid_argument("motor coupling: threshold " + std::to_string(threshold_) +
                                " is negative");
  if (delay_ < 1)
    throw std::invalid_argument("motor coupling: delay " + std::to_string(delay_) +
                                " is under 1 step");
  if (sign_ != 1 && sign_ != -1)
    throw std::invalid_argument("motor coupling: sign " + std::to_string(sign_) +
                                " is neither 1 nor -1");
  ring_.assign(static_cast<std::size_t>(delay_) * perm_.size(), 0.0);
}

MotorCoupling MotorCoupling::shift(std::size_t m, long shift, double threshold, int delay,
                                   double sign) {
  // (i + shift) mod m, for a shift of either sign
  std::vector<std::size_t> perm(m);
  const long size = static_cast<long>(m);
  for (long i = 0; i < size; ++i)
    perm[static_cast<std::size_t>(i)] =
        static_cast<std::size_t>(((i + shift) % size + size) % size);
  return MotorCoupling(std::move(perm), threshold, delay, sign);
}

namespace {
void check(std::size_t m, std::span<const double> y, std::span<double> target) {
  if (y.size() != m || target.size() != m)
    throw std::invalid_argument("motor coupling: " + std::to_string(y.size()) + " commands and " +
                                std::to_string(target.size()) + " targets for " +
                                std::to_string(m) + " motors");
}
}  // namespace

void MotorCoupling::targets(std::span<const double> y, std::span<double> target) const {
  check(perm_.size(), y, target);
  fill(y, y, target);
}

void MotorCoupling::fill(std::span<const double> sources, std::span<const double> y,
                         std::span<double> target) const {
  // pulled towards the source's command (or its opposite) only when it is decided enough
  for (std::size_t i = 0; i < perm_.size(); ++i) {
    const double source = sources[perm_[i]];
    const double t = std::abs(source) >= threshold_ ? sign_ * source : y[i];
    target[i] = std::clamp(t, -0.95, 0.95);
  }
}

void MotorCoupling::push(std::span<const double> y, std::span<double> target) {
  const std::size_t m = perm_.size();
  check(m, y, target);
  // remember y; the sources are the oldest row kept (delay steps back once the ring is full)
  std::copy(y.begin(), y.end(), ring_.begin() + static_cast<std::ptrdiff_t>(next_ * m));
  const auto rows = static_cast<std::size_t>(delay_);
  next_ = (next_ + 1) % rows;
  filled_ = std::min(filled_ + 1, rows);
  const std::size_t oldest = filled_ < rows ? 0 : next_;
  fill(std::span<const double>(ring_).subspan(oldest * m, m), y, target);
}

std::vector<double> MotorCoupling::history() const {
  // the rows written, oldest first
  const std::size_t m = perm_.size(), rows = static_cast<std::size_t>(delay_);
  std::vector<double> out;
  out.reserve(filled_ * m);
  const std::size_t first = filled_ < rows ? 0 : next_;
  for (std::size_t k = 0; k < filled_; ++k) {
    const auto row = ring_.begin() + static_cast<std::ptrdiff_t>(((first + k) % rows) * m);
    out.insert(out.end(), row, row + static_cast<std::ptrdiff_t>(m));
  }
  return out;
}

void MotorCoupling::restore_history(std::span<const double> values) {
  const std::size_t m = perm_.size(), rows = static_cast<std::size_t>(delay_);
  if (values.size() % m != 0 || values.size() > rows * m)
    throw std::invalid_argument("motor coupling: a history of " + std::to_string(values.size()) +
                                " values for " + std::to_string(m) + " motors and delay " +
                                std::to_string(delay_));
  std::fill(ring_.begin(), ring_.end(), 0.0);
  std::copy(values.begin(), values.end(), ring_.begin());
  filled_ = values.size() / m;
  next_ = filled_ % rows;
}

}  // namespace playful::control

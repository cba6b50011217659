#include "playful/control/noise.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace playful::control {

void NoiseConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void NoiseConfig::bind(ParamTable& t, const std::string& p) {
  t.choice(
      p + ".kind", kind,
      {{"none", NoiseKind::none}, {"white", NoiseKind::white}, {"coloured", NoiseKind::coloured}},
      "sensor noise: none, white (uniform) or coloured (m += sqrt(tau) u - tau m)");
  t.real(p + ".strength", strength, {0, 10}, "-", "u is uniform in [-strength, strength]");
  t.real(p + ".tau", tau, Range::positive(1), "-",
         "coloured noise: relaxation rate of the mean per control step");
}

Noise::Noise(std::size_t channels, const NoiseConfig& config, std::uint64_t seed)
    : cfg_(config), rng_(seed), mean_(channels, 0.0) {
  cfg_.validate();
}

void Noise::add(std::span<double> x) {
  if (x.size() != mean_.size()) throw std::invalid_argument("noise: wrong number of channels");
  if (cfg_.kind == NoiseKind::none) return;
  const double root_tau = std::sqrt(cfg_.tau);
  for (std::size_t i = 0; i < x.size(); ++i) {
    // uniform in [-strength, strength] from the top 53 bits: the same numbers on every platform
    const double unit = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    const double u = cfg_.strength * (2.0 * unit - 1.0);
    if (cfg_.kind == NoiseKind::white) {
      x[i] += u;
    } else {
      mean_[i] += root_tau * u - cfg_.tau * mean_[i];
      x[i] += mean_[i];
    }
  }
}

std::string Noise::rng_state() const {
  std::ostringstream os;
  os << rng_;
  return os.str();
}

void Noise::restore(const std::string& rng_state, const std::vector<double>& means) {
  if (means.size() != mean_.size())
    throw InputError("noise state: " + std::to_string(means.size()) + " means, expected " +
                     std::to_string(mean_.size()));
  for (double m : means)
    if (!std::isfinite(m)) throw InputError("noise state: a mean is not finite");
  // the generator's text form: 312 words and an index; anything else is rejected
  std::istringstream is(rng_state);
  std::mt19937_64 rng;
  is >> rng;
  if (is.fail() || !(is >> std::ws).eof())
    throw InputError("noise state: the generator state is malformed");
  rng_ = rng;
  mean_ = means;
}

}  // namespace playful::control

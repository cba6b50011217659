// noise.hpp: seeded sensor noise, white or coloured (a mean that wanders), added per channel.
#pragma once

#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "playful/params.hpp"

namespace playful::control {

/// Kinds of noise.
enum class NoiseKind { none, white, coloured };

/// Parameters of the sensor noise.
struct NoiseConfig {
  NoiseKind kind = NoiseKind::coloured;  ///< none, white (uniform) or coloured
  double strength = 0.1;                 ///< u is uniform in [-strength, strength]
  double tau = 0.05;                     ///< coloured: m += sqrt(tau) u - tau m
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "noise") const;
  /// binds every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "noise");
};

/// Adds noise to a vector in place; deterministic for a seed. Allocates only at construction.
class Noise {
 public:
  /// noise for `channels` values, seeded
  Noise(std::size_t channels, const NoiseConfig& config, std::uint64_t seed);
  /// adds one sample per channel to x (x.size() == channels)
  void add(std::span<double> x);
  /// the generator's state in the standard text form of std::mt19937_64 (for checkpoints)
  std::string rng_state() const;
  /// the coloured noise's current means, one per channel
  const std::vector<double>& means() const { return mean_; }
  /// continues from a saved rng_state() and means(); throws InputError when malformed
  void restore(const std::string& rng_state, const std::vector<double>& means);

 private:
  NoiseConfig cfg_;
  std::mt19937_64 rng_;
  std::vector<double> mean_;
};

}  // namespace playful::control

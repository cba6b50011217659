// body_math.hpp: range checks the library bodies share. Internal to src/physics/bodies; their
// vectors and rotations are those of playful/math.hpp.
#pragma once

#include <cmath>
#include <numbers>
#include <string>

#include "playful/params.hpp"
#include "playful/scene.hpp"

namespace playful::physics::detail {

/// throws InputError unless lo <= value <= hi, naming the member
inline void check_range(const std::string& name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi))
    throw InputError(name + ": " + format_real(value) + " is out of range [" + format_real(lo) +
                     ", " + format_real(hi) + "]");
}

/// throws InputError unless lo < value <= hi, naming the member
inline void check_positive(const std::string& name, double value, double hi) {
  if (!(value > 0 && value <= hi))
    throw InputError(name + ": " + format_real(value) + " is out of range (0, " + format_real(hi) +
                     "]");
}

/// throws InputError unless lo <= value <= hi for an integer member
inline void check_count(const std::string& name, long long value, long long lo, long long hi) {
  if (value < lo || value > hi)
    throw InputError(name + ": " + std::to_string(value) + " is out of range [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

/// checks every bound member of a config against the range it is bound with, by binding a copy
/// and setting each parameter to its own value; throws InputError naming the member and value
template <class Config>
void check_bound_ranges(const Config& config, const std::string& prefix) {
  Config copy = config;
  ParamTable table;
  copy.bind(table, prefix);
  for (const auto& p : table.params()) p.set(p.get());
}

}  // namespace playful::physics::detail

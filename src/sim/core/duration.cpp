#include "playful/sim/core/duration.hpp"

#include <cctype>
#include <cmath>
#include <stdexcept>

#include "playful/params.hpp"

namespace playful::sim {

namespace {
// the longest run a duration may ask for, s of simulated time (about three years)
constexpr double kLongest = 1e8;
}  // namespace

Duration Duration::parse(const std::string& text, const std::string& what) {
  // split the number from its unit
  std::size_t i = 0;
  while (i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.' ||
                             text[i] == 'e' || text[i] == 'E' || text[i] == '+' || text[i] == '-'))
    ++i;
  const std::string number = text.substr(0, i), unit = text.substr(i);
  Duration d;
  d.text_ = text;
  d.what_ = what;
  try {
    d.value_ = parse_real(number, what);
  } catch (const InputError&) {
    throw InputError(what + ": '" + text + "' is not a duration (e.g. 90s, 10m, 1h, 5000steps)");
  }
  if (d.value_ < 0) throw InputError(what + ": '" + text + "' is negative");
  // the unit: seconds, minutes, hours, or control steps
  if (unit == "m" || unit == "min")
    d.value_ *= 60;
  else if (unit == "h")
    d.value_ *= 3600;
  else if (unit == "steps") {
    d.in_steps_ = true;
    if (d.value_ != std::floor(d.value_))
      throw InputError(what + ": '" + text + "' is not a whole number of steps");
  } else if (!unit.empty() && unit != "s")
    throw InputError(what + ": '" + text + "' has an unknown unit '" + unit +
                     "' (use s, m, h or steps)");
  if (!std::isfinite(d.value_) || (!d.in_steps_ && d.value_ > kLongest))
    throw InputError(what + ": '" + text + "' is too long");
  return d;
}

double Duration::seconds(double control_period) const {
  if (!(control_period > 0)) throw std::invalid_argument("Duration: control period must be > 0");
  if (!in_steps_) return value_;
  const double s = value_ * control_period;
  if (!(s <= kLongest)) throw InputError(what_ + ": '" + text_ + "' is too long");
  return s;
}

std::uint64_t Duration::steps(double control_period) const {
  const double s = seconds(control_period);
  if (in_steps_) return static_cast<std::uint64_t>(std::llround(value_));
  return static_cast<std::uint64_t>(std::llround(s / control_period));
}

}  // namespace playful::sim

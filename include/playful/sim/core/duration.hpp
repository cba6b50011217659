// duration.hpp: a length of simulated time as the user writes it on the command line, parsed
// once and resolved against the program's own control period.
#pragma once

#include <cstdint>
#include <string>

namespace playful::sim {

/// A run length: seconds of simulated time ("90s", "10m", "1.5h"; a bare number is seconds), or
/// a number of control steps ("5000steps"), which only the program's control period turns into
/// time. Parsing checks the text; resolving needs the period.
class Duration {
 public:
  /// Parses `text`; throws InputError naming `what` (the option, e.g. "--simtime") and the text
  /// when it is malformed, negative or longer than 1e8 s.
  static Duration parse(const std::string& text, const std::string& what = "--simtime");
  /// the simulated time at `control_period` s per control step (> 0), s; throws InputError
  /// when a number of steps comes to more than 1e8 s
  double seconds(double control_period) const;
  /// the number of control steps at `control_period` s per step (a time is rounded to the
  /// nearest whole step)
  std::uint64_t steps(double control_period) const;
  /// true when given as a number of control steps
  bool in_steps() const { return in_steps_; }
  /// the text as given
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  std::string what_;
  double value_ = 0;  // seconds, or steps
  bool in_steps_ = false;
};

}  // namespace playful::sim

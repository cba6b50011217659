// observer.hpp: the two interfaces through which the rest of a run sees the experiment: a
// StepObserver looks after every control step (the recorder, the metrics, the frames), a
// MetricsSink receives named numbers for summary.json.
#pragma once

#include <optional>
#include <span>
#include <string>

namespace playful::sim {

class Experiment;

/// Something that looks at the experiment after every control step (recorder, metric, renderer).
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  /// called once after each control step; must not allocate in steady state
  virtual void observe(const Experiment& experiment) = 0;
};

/// Receives named metric values (the summary writer implements it; a dotted name such as
/// "modes.fractions.walk" is an entry of nested objects).
class MetricsSink {
 public:
  virtual ~MetricsSink() = default;
  /// a number, or null when `value` is empty
  virtual void number(const std::string& name, std::optional<double> value) = 0;
  /// an array of numbers, each null when empty
  virtual void numbers(const std::string& name, std::span<const std::optional<double>> values) = 0;
};

}  // namespace playful::sim

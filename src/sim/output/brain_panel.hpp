// brain_panel.hpp (internal): what the brain panel (--overlay, render/overlay.hpp) shows, gathered
// from the experiment: the controller's C matrix, the last overlay.history_s of the sensors, the
// motors, E and the feedback strength in rings sized once, and the modes observer's last label.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "playful/render/overlay.hpp"
#include "playful/sim/analysis/modes.hpp"
#include "playful/sim/core/experiment.hpp"

namespace playful::sim {

/// Keeps the panel's time series and fills its OverlayData for each frame; allocates nothing
/// after construction.
class BrainPanel {
 public:
  /// The most samples a plot keeps over its history (fewer when the control period is longer).
  static constexpr int kSamples = 250;

  /// Rings for `experiment`'s sensors and motors and its controller's scalars (E and feedback,
  /// or DEP's norming) over config.history_s; `modes` (may be null: the label is "-") gives the
  /// label and must outlive the panel.
  BrainPanel(const Experiment& experiment, const render::OverlayConfig& config,
             const ModesObserver* modes);

  /// Takes a sample when its interval (history_s / kSamples, at least a control period) has
  /// passed; call after every control step.
  void sample(const Experiment& experiment);

  /// The panel's data now: the controller's C (none for a brain without one), the rings, the
  /// label. Valid until the next call of either function.
  const render::OverlayData& data(const Experiment& experiment);

  /// Simulated seconds between samples.
  double interval() const { return interval_; }

 private:
  // a ring of `capacity` samples of `channels` values
  struct Ring {
    std::vector<float> values;
    int channels = 0, capacity = 0, count = 0, newest = -1;
    void push(std::span<const double> v);
  };
  const ModesObserver* modes_;
  double history_s_;
  double interval_;
  double next_ = 0;
  std::vector<std::size_t> scalar_index_;  // inspectables plotted, one ring each
  std::vector<double> scalar_values_;      // this sample's values of those
  std::vector<Ring> rings_;                // sensors, motors, then the scalars
  std::vector<render::OverlayPlot> plots_;
  std::vector<double> matrix_;  // C, row-major
  std::array<char, 48> label_{};
  render::OverlayData data_;
};

}  // namespace playful::sim

// brain_panel.cpp: the brain panel's data from the experiment (brain_panel.hpp).
#include "sim/output/brain_panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string_view>

namespace playful::sim {

namespace {

// the controller's scalars the panel plots, in this order, when it has them
constexpr std::array<std::string_view, 3> kScalars = {"E", "feedback", "norming"};

}  // namespace

void BrainPanel::Ring::push(std::span<const double> v) {
  newest = (newest + 1) % capacity;
  float* slot =
      values.data() + static_cast<std::size_t>(newest) * static_cast<std::size_t>(channels);
  for (int i = 0; i < channels; ++i) slot[i] = static_cast<float>(v[static_cast<std::size_t>(i)]);
  count = std::min(count + 1, capacity);
}

BrainPanel::BrainPanel(const Experiment& e, const render::OverlayConfig& config,
                       const ModesObserver* modes)
    : modes_(modes), history_s_(config.history_s) {
  config.validate();
  // the sampling: kSamples over the history, never more often than the control period
  interval_ = std::max(e.control_period(), history_s_ / kSamples);
  const int capacity = static_cast<int>(std::ceil(history_s_ / interval_ - 1e-9)) + 1;
  const auto& names = e.inspectable_names();
  for (std::string_view want : kScalars)
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == want) scalar_index_.push_back(i);
  scalar_values_.assign(scalar_index_.size(), 0.0);
  // the rings and their plots: sensors and motors on [-1, 1], the scalars scaled to their range
  auto ring = [capacity](std::size_t channels) {
    Ring r;
    r.channels = static_cast<int>(channels);
    r.capacity = capacity;
    r.values.assign(static_cast<std::size_t>(capacity) * channels, 0.0f);
    return r;
  };
  rings_.push_back(ring(e.sensors().size()));
  rings_.push_back(ring(e.motors().size()));
  for (std::size_t k = 0; k < scalar_index_.size(); ++k) rings_.push_back(ring(1));
  plots_.resize(rings_.size());
  plots_[0].name = "sensors x";
  plots_[1].name = "motors y";
  plots_[0].weight = plots_[1].weight = 2;
  // the captions are constants: a controller swapped in later does not leave them dangling
  for (std::size_t k = 0; k < scalar_index_.size(); ++k) {
    const std::string_view name = names[scalar_index_[k]];
    for (std::string_view known : kScalars)
      if (name == known) plots_[2 + k].name = known == "feedback" ? "feedback strength" : known;
    plots_[2 + k].autoscale = true;
  }
  if (const auto* c = e.brain_matrices().m[0])
    matrix_.assign(static_cast<std::size_t>(c->size()), 0);
  next_ = e.time();
}

void BrainPanel::sample(const Experiment& e) {
  if (e.time() + 1e-9 < next_) return;
  // the next sample one interval on, or one interval from now after a gap
  next_ = std::max(next_ + interval_, e.time() + 0.5 * interval_);
  rings_[0].push(e.sensors());
  rings_[1].push(e.motors());
  // a scalar the controller no longer has (one swapped in) is a gap in its plot
  const std::size_t known = e.inspectable_names().size();
  for (std::size_t k = 0; k < scalar_index_.size(); ++k) {
    scalar_values_[k] = scalar_index_[k] < known ? e.inspectable(scalar_index_[k])
                                                 : std::numeric_limits<double>::quiet_NaN();
    rings_[2 + k].push(std::span<const double>(&scalar_values_[k], 1));
  }
}

const render::OverlayData& BrainPanel::data(const Experiment& e) {
  for (std::size_t i = 0; i < rings_.size(); ++i) {
    const Ring& r = rings_[i];
    render::OverlayPlot& p = plots_[i];
    p.ring = r.values;
    p.channels = r.channels;
    p.capacity = r.capacity;
    p.count = r.count;
    p.newest = std::max(r.newest, 0);
  }
  // C as it is now, row-major (a brain swapped for one without C shows none)
  data_.matrix = {};
  data_.matrix.name = "C";
  const auto* c = e.brain_matrices().m[0];
  if (c && static_cast<std::size_t>(c->size()) == matrix_.size()) {
    for (Eigen::Index r = 0; r < c->rows(); ++r)
      for (Eigen::Index k = 0; k < c->cols(); ++k)
        matrix_[static_cast<std::size_t>(r * c->cols() + k)] = (*c)(r, k);
    data_.matrix.values = matrix_;
    data_.matrix.rows = static_cast<int>(c->rows());
    data_.matrix.cols = static_cast<int>(c->cols());
  }
  // the mode of the last completed window ("-" without the modes observer or before a window)
  const char* mode = modes_ ? modes_->last_label() : nullptr;
  const int n = std::snprintf(label_.data(), label_.size(), "mode: %s", mode ? mode : "-");
  data_.label = std::string_view(label_.data(), static_cast<std::size_t>(std::clamp(
                                                    n, 0, static_cast<int>(label_.size()) - 1)));
  data_.plots = plots_;
  data_.history_s = history_s_;
  return data_;
}

}  // namespace playful::sim

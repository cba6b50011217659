#include "playful/robots/snake/modes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "playful/math.hpp"
#include "playful/sim/core/experiment.hpp"

namespace playful::sim {

void SnakeModesConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void SnakeModesConfig::bind(ParamTable& t, const std::string& prefix) {
  const std::string p = prefix + ".";
  t.real(p + "coil_ratio", coil_ratio, {0, 1}, "-",
         "coiled: head-to-tail distance below this x the chain length");
  t.real(p + "hurl_factor", hurl_factor, {1, 1000}, "-",
         "hurl: centre speed above this x the last window's median");
  t.real(p + "hurl_speed", hurl_speed, {0, 100}, "m/s", "hurl: and above this");
  t.real(p + "snake_air", snake_air, Range::open_closed(0, 60), "s",
         "snake jump: every segment off the ground this long");
  t.real(p + "wave_sync", wave_sync, {0, 1}, "-",
         "wave: this fraction of the joints share the top frequency");
  t.real(p + "wave_amplitude", wave_amplitude, {0, 10}, "-", "wave: sensor amplitude at least");
}

namespace {

constexpr const char* kSnake[] = {"jump", "hurl", "coiled", "rest", "wave", "irregular"};

// a chain of segments: flights, hurls of the centre, coiling, travelling waves in the joints
class SnakeRules final : public ModeRules {
 public:
  SnakeRules(const Experiment& e, const SnakeModesConfig& cfg, std::size_t samples_per_window)
      : cfg_(cfg), speeds_(samples_per_window + 1), last_speeds_(samples_per_window + 1) {
    const auto parts = e.robot().parts();
    double total = 0;
    for (const auto* b : parts) total += b->mass();
    for (const auto* b : parts) weights_.push_back(total > 0 ? b->mass() / total : 0);
    // joints whose sensors alternate yaw and pitch are compared with the next of their kind
    const auto& names = e.robot().sensor_names();
    stride_ = names.size() > 1 && names[1].starts_with("pitch") ? 2 : 1;
  }
  std::span<const char* const> labels() const override { return kSnake; }
  std::span<const char* const> feature_names() const override { return kNames; }
  void step(const Experiment& e, double dt) override {
    // airborne: no segment touches the ground; a jump once a flight lasts snake_air
    bool any = false;
    for (const auto* b : e.robot().parts()) any = any || (b->touching() != 0);
    if (!any) {
      air_ += dt;
      air_total_ += dt;
      flight_ += dt;
      if (flight_ >= cfg_.snake_air && !counted_) {
        counted_ = true;
        ++jumps_;
        ++window_jumps_;
      }
    } else {
      flight_ = 0;
      counted_ = false;
    }
    time_ += dt;
    total_time_ += dt;
  }
  void sample(const Experiment& e, double dt) override {
    // the centre of mass, its speed, and the chain's head-to-tail ratio
    const auto parts = e.robot().parts();
    if (parts.size() < 2) return;
    Vec3 c{0, 0, 0};
    double path = 0;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const Vec3 p = parts[i]->position();
      for (int k = 0; k < 3; ++k) c[k] += weights_[i] * p[k];
      if (i > 0) path += norm(sub(p, parts[i - 1]->position()));
    }
    ratio_sum_ +=
        path > 0 ? norm(sub(parts.front()->position(), parts.back()->position())) / path : 1;
    if (has_last_ && dt > 0) {
      const double v = std::hypot(c[0] - last_centre_[0], c[1] - last_centre_[1]) / dt;
      // a hurl: the speed rising past hurl_factor x the last window's median and hurl_speed
      const double bar = std::max(cfg_.hurl_speed, cfg_.hurl_factor * last_median_);
      if (v > bar && last_v_ <= bar && has_median_) {
        ++hurls_;
        ++window_hurls_;
      }
      last_v_ = v;
      if (count_ < speeds_.size()) speeds_[count_++] = v;
    }
    last_centre_ = c;
    has_last_ = true;
    ++samples_;
  }
  const char* label(const WindowView& w, std::span<double> out) override {
    const double ratio = samples_ > 0 ? ratio_sum_ / static_cast<double>(samples_) : 1;
    const double lag = mean_lag(w);
    out[0] = ratio;
    out[1] = time_ > 0 ? air_ / time_ : 0;
    out[2] = window_hurls_;
    out[3] = window_jumps_;
    out[4] = lag;
    const char* label = "irregular";
    if (window_jumps_ > 0)
      label = "jump";
    else if (window_hurls_ > 0)
      label = "hurl";
    else if (ratio < cfg_.coil_ratio)
      label = "coiled";
    else if (w.rest)
      label = "rest";
    else if (!std::isnan(lag) && w.generic.sync >= cfg_.wave_sync &&
             w.generic.dominant_amp >= cfg_.wave_amplitude)
      label = "wave";

    // this window's median speed is the next one's reference
    std::copy(speeds_.begin(), speeds_.begin() + static_cast<std::ptrdiff_t>(count_),
              last_speeds_.begin());
    last_median_ = median_of(last_speeds_, count_);
    has_median_ = count_ > 0;
    count_ = samples_ = 0;
    ratio_sum_ = air_ = time_ = 0;
    window_hurls_ = window_jumps_ = 0;
    return label;
  }
  void report(MetricsSink& sink) const override {
    sink.number("hurls", hurls_);
    sink.number("jumps", jumps_);
    sink.number("airborne_fraction",
                total_time_ > 0 ? std::optional<double>(air_total_ / total_time_) : std::nullopt);
  }

 private:
  // the mean phase lag between neighbouring joints at the dominant frequency, if most lags
  // (80 %) share one sign and it exceeds 0.1 rad; NaN otherwise (or with fewer than 3 joints)
  double mean_lag(const WindowView& w) const {
    const std::size_t n = w.phase.size();
    if (n < 3 * stride_) return std::numeric_limits<double>::quiet_NaN();
    double sum = 0;
    int positive = 0, count = 0;
    for (std::size_t j = 0; j + stride_ < n; ++j) {
      double d = w.phase[j + stride_] - w.phase[j];
      d = std::remainder(d, 2 * std::numbers::pi);
      sum += d;
      positive += d > 0;
      ++count;
    }
    const double share = std::max(positive, count - positive) / static_cast<double>(count);
    const double mean = sum / count;
    return share >= 0.8 && std::abs(mean) > 0.1 ? mean : std::numeric_limits<double>::quiet_NaN();
  }

  static constexpr const char* kNames[] = {"end_ratio", "airborne", "hurls", "jumps", "lag_rad"};
  SnakeModesConfig cfg_;
  std::vector<double> weights_;
  std::size_t stride_ = 1;
  std::vector<double> speeds_, last_speeds_;
  std::size_t count_ = 0, samples_ = 0;
  Vec3 last_centre_{0, 0, 0};
  bool has_last_ = false, has_median_ = false, counted_ = false;
  double last_v_ = 0, last_median_ = 0;
  double ratio_sum_ = 0, air_ = 0, air_total_ = 0, flight_ = 0, time_ = 0, total_time_ = 0;
  int hurls_ = 0, jumps_ = 0, window_hurls_ = 0, window_jumps_ = 0;
};

}  // namespace

std::unique_ptr<ModeRules> SnakeModes::make(const Experiment& e, const ModesConfig&,
                                            const WindowShape& window) const {
  config.validate();
  return std::make_unique<SnakeRules>(e, config, window.samples);
}

}  // namespace playful::sim

#include "playful/robots/stamper/modes.hpp"

#include <cmath>
#include <numbers>

#include "playful/math.hpp"
#include "playful/sim/core/experiment.hpp"

namespace playful::sim {

void StamperModesConfig::validate(const std::string& prefix) const {
  validate_bound(*this, prefix);
}

void StamperModesConfig::bind(ParamTable& t, const std::string& prefix) {
  const std::string p = prefix + ".";
  t.real(p + "drift_m", drift_m, {0, 100}, "m", "drift: moved this far in the window");
  rocking.bind(t, p + "rocking");
}

namespace {

constexpr const char* kStamper[] = {"rest", "rock", "stamp", "drift", "irregular"};

// the stamper: stamps and rocks from RockingMetrics' events, drifts over the ground
class StamperRules final : public ModeRules {
 public:
  explicit StamperRules(const StamperModesConfig& cfg) : cfg_(cfg), events_(cfg.rocking) {}
  std::span<const char* const> labels() const override { return kStamper; }
  std::span<const char* const> feature_names() const override { return kNames; }
  void step(const Experiment& e, double dt) override {
    events_.observe(e);
    const double roll = roll_about_x(e.robot().main_body().pose().rotation);
    roll_sq_ += roll * roll * dt;
    time_ += dt;
  }
  const char* label(const WindowView& w, std::span<double> out) override {
    const int rocks = events_.rocks() - rocks_, stamps = events_.stamps() - stamps_;
    rocks_ = events_.rocks();
    stamps_ = events_.stamps();
    out[0] = time_ > 0 ? std::sqrt(roll_sq_ / time_) * 180 / std::numbers::pi : 0;
    out[1] = rocks;
    out[2] = stamps;
    out[3] = w.displacement;
    roll_sq_ = time_ = 0;
    if (w.rest) return "rest";
    if (rocks > 0) return "rock";
    if (stamps > 0) return "stamp";
    if (w.displacement >= cfg_.drift_m) return "drift";
    return "irregular";
  }
  void report(MetricsSink& sink) const override { events_.report(sink); }

 private:
  static constexpr const char* kNames[] = {"roll_rms_deg", "rocks", "stamps", "drift_m"};
  StamperModesConfig cfg_;
  RockingMetrics events_;
  int rocks_ = 0, stamps_ = 0;
  double roll_sq_ = 0, time_ = 0;
};

}  // namespace

std::unique_ptr<ModeRules> StamperModes::make(const Experiment&, const ModesConfig&,
                                              const WindowShape&) const {
  config.validate();
  return std::make_unique<StamperRules>(config);
}

}  // namespace playful::sim

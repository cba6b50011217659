#include "playful/robots/wheeled/modes.hpp"

#include <cmath>
#include <limits>

#include "playful/math.hpp"
#include "playful/sim/core/experiment.hpp"

namespace playful::sim {

void WheeledModesConfig::validate(const std::string& prefix) const {
  validate_bound(*this, prefix);
}

void WheeledModesConfig::bind(ParamTable& t, const std::string& prefix) {
  const std::string p = prefix + ".";
  t.real(p + "spin_rate", spin_rate, {0, 1000}, "rad/s", "spin: turning at least this fast");
  t.real(p + "curve_kappa", curve_kappa, {0, 1000}, "1/m", "curve: median path curvature");
  t.real(p + "spin_kappa", spin_kappa, {0, 1e6}, "1/m",
         "spin: turning this tightly even if the centre moves");
  t.real(p + "wall_fraction", wall_fraction, {0, 1}, "-",
         "wall: touching a wall this fraction of the window");
}

namespace {

constexpr const char* kWheeled[] = {"wall", "rest", "spin", "straight", "curve", "irregular"};

// wheels: along walls, spinning on the spot, straight runs and curves
class WheeledRules final : public ModeRules {
 public:
  WheeledRules(const WheeledModesConfig& cfg, double move_speed)
      : cfg_(cfg), move_speed_(move_speed) {}
  std::span<const char* const> labels() const override { return kWheeled; }
  std::span<const char* const> feature_names() const override { return kNames; }
  void step(const Experiment& e, double dt) override {
    bool wall = false;
    for (const auto* b : e.robot().parts())
      wall = wall || (b->touching() & physics::category::obstacle) != 0;
    if (wall) wall_ += dt;
    time_ += dt;
  }
  void sample(const Experiment& e, double) override {
    const physics::Body& chassis = e.robot().main_body();
    yaw_sum_ += std::abs(chassis.angular_velocity()[2]);
    ++samples_;
  }
  const char* label(const WindowView& w, std::span<double> out) override {
    const double yaw = samples_ > 0 ? yaw_sum_ / static_cast<double>(samples_) : 0;
    const double wall = time_ > 0 ? wall_ / time_ : 0;
    const double kappa = w.speed > 1e-9 ? yaw / w.speed : std::numeric_limits<double>::infinity();
    out[0] = yaw;
    out[1] = std::isfinite(kappa) ? kappa : std::numeric_limits<double>::quiet_NaN();
    out[2] = wall;
    const bool moving = w.speed >= move_speed_;
    const char* label = "irregular";
    if (wall >= cfg_.wall_fraction)
      label = "wall";
    else if (w.rest)
      label = "rest";
    else if (yaw >= cfg_.spin_rate && (!moving || kappa >= cfg_.spin_kappa))
      label = "spin";
    else if (moving && kappa < cfg_.curve_kappa)
      label = "straight";
    else if (moving)
      label = "curve";
    yaw_sum_ = wall_ = time_ = 0;
    samples_ = 0;
    return label;
  }

 private:
  static constexpr const char* kNames[] = {"yaw_rate", "curvature", "wall_fraction"};
  WheeledModesConfig cfg_;
  double move_speed_;
  double yaw_sum_ = 0, wall_ = 0, time_ = 0;
  std::size_t samples_ = 0;
};

}  // namespace

std::unique_ptr<ModeRules> WheeledModes::make(const Experiment&, const ModesConfig& modes,
                                              const WindowShape&) const {
  config.validate();
  return std::make_unique<WheeledRules>(config, modes.move_speed);
}

}  // namespace playful::sim

#include "playful/robots/stamper/rocking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "playful/math.hpp"
#include "playful/sim/core/experiment.hpp"

namespace playful::sim {

void RockingConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void RockingConfig::bind(ParamTable& t, const std::string& p) {
  t.real(p + ".rock_angle", rock_angle, Range::open_closed(0, 1.5), "rad",
         "a rock swings the roll from beyond -this to beyond +this");
  t.real(p + ".min_air", min_air, {0, 60}, "s",
         "a stamp: a foot this long off the ground, then down");
}

RockingMetrics::RockingMetrics(const RockingConfig& config) : cfg_(config) { cfg_.validate(); }

void RockingMetrics::observe(const Experiment& e) {
  const auto feet = e.robot().feet();
  if (!started_) {
    // sized once, at the first step
    started_ = true;
    start_ = last_time_ = e.time() - e.control_period();
    lifted_at_.assign(feet.size(), std::numeric_limits<double>::quiet_NaN());
  }
  const double t = e.time();
  const double dt = t - last_time_;
  last_time_ = t;

  // the roll about the main body's own x axis, and the rocks from side to side
  const double roll = roll_about_x(e.robot().main_body().pose().rotation);
  roll_sq_ += roll * roll * dt;
  roll_max_ = std::max(roll_max_, std::abs(roll));
  const int side = roll > cfg_.rock_angle ? 1 : roll < -cfg_.rock_angle ? -1 : 0;
  if (side != 0 && side != side_) {
    if (side_ != 0) {
      ++rocks_;
      if (!first_rock_) first_rock_ = t;
    }
    side_ = side;
  }

  // the feet: lifted off, put down again after min_air (a stamp); none on the ground
  bool any_down = false;
  for (std::size_t f = 0; f < feet.size(); ++f) {
    const bool down = (feet[f]->touching() & physics::category::ground) != 0;
    any_down = any_down || down;
    if (!down && std::isnan(lifted_at_[f])) lifted_at_[f] = t;
    if (down && !std::isnan(lifted_at_[f])) {
      if (t - lifted_at_[f] >= cfg_.min_air) {
        ++stamps_;
        if (!first_stamp_) first_stamp_ = t;
      }
      lifted_at_[f] = std::numeric_limits<double>::quiet_NaN();
    }
  }
  if (!feet.empty() && !any_down) airborne_ += dt;
}

void RockingMetrics::report(MetricsSink& sink) const {
  const double span = last_time_ - start_;
  const double minutes = span / 60;
  constexpr double kDeg = 180 / 3.14159265358979323846;
  sink.number("roll_rms_deg",
              span > 0 ? std::optional<double>(std::sqrt(roll_sq_ / span) * kDeg) : std::nullopt);
  sink.number("roll_max_deg", roll_max_ * kDeg);
  sink.number("rocks", rocks_);
  sink.number("rocks_per_min",
              minutes > 0 ? std::optional<double>(rocks_ / minutes) : std::nullopt);
  sink.number("stamps", stamps_);
  sink.number("stamps_per_min",
              minutes > 0 ? std::optional<double>(stamps_ / minutes) : std::nullopt);
  sink.number("airborne_fraction",
              span > 0 ? std::optional<double>(airborne_ / span) : std::nullopt);
  sink.number("first_rock_s", first_rock_);
  sink.number("first_stamp_s", first_stamp_);
}

}  // namespace playful::sim

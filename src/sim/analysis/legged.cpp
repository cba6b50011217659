// legged.cpp: the legged events (jumps, rears, hops) and the legged mode rules. The gait is read
// in gait.cpp.
#include "playful/sim/analysis/legged.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <string_view>

#include "playful/math.hpp"
#include "playful/sim/core/experiment.hpp"

namespace playful::sim {

void LeggedConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void LeggedConfig::bind(ParamTable& t, const std::string& p) {
  t.real(p + ".jump_min_air", jump_min_air, Range::open_closed(0, 10), "s",
         "a jump: every foot off the ground at least this long");
  t.real(p + ".jump_speed", jump_speed, {0, 100}, "m/s",
         "a jump: the trunk left the ground at least this fast upwards");
  t.real(p + ".rear_min", rear_min, Range::open_closed(0, 60), "s",
         "a rear: both front feet off at least this long");
  t.real(p + ".rear_pitch", rear_pitch, {0, 1.5}, "rad",
         "a rear: the trunk pitched up at least this much");
  t.real(p + ".hop_period", hop_period, Range::open_closed(0, 10), "s",
         "a hop bout: two hind take-offs in a rear closer than this");
}

LeggedMetrics::LeggedMetrics(const LeggedConfig& config) : cfg_(config) { cfg_.validate(); }

void LeggedMetrics::observe(const Experiment& e) {
  const auto feet = e.robot().feet();
  const double t = e.time();
  if (!seen_) {
    seen_ = true;
    legged_ = feet.size() == 4 || feet.size() == 6;
    last_time_ = t - e.control_period();
  }
  const double dt = t - last_time_;
  last_time_ = t;
  if (!legged_) return;
  constexpr std::uint32_t kSupport = physics::category::ground | physics::category::obstacle;
  // front pair first, hind pair last (four or six feet)
  const std::size_t n = feet.size();
  bool down[6] = {false, false, false, false, false, false};
  bool any_down = false;
  for (std::size_t f = 0; f < n; ++f) {
    down[f] = (feet[f]->touching() & kSupport) != 0;
    any_down = any_down || down[f];
  }
  const physics::Body& trunk = e.robot().main_body();
  const double z = trunk.position()[2];
  const double vz = trunk.linear_velocity()[2];

  // flight: from the first step with every foot off to the first one with a foot down again;
  // the trunk's height and upward speed at that first step are the take-off's
  if (!any_down && !flying_) {
    flying_ = true;
    takeoff_ = t;
    takeoff_z_ = z;
    takeoff_vz_ = vz;
    peak_z_ = z;
  }
  if (flying_) peak_z_ = std::max(peak_z_, z);
  if (any_down) {
    if (flying_ && t - takeoff_ >= cfg_.jump_min_air && takeoff_vz_ >= cfg_.jump_speed) {
      ++jumps_;
      max_jump_ = std::max(max_jump_, peak_z_ - takeoff_z_);
      if (!first_jump_) first_jump_ = takeoff_;
    }
    flying_ = false;
  }

  // rear: both front feet off long enough, the trunk's long axis pitched up
  const double pitch = std::asin(std::clamp(column(trunk.pose().rotation, 0)[2], -1.0, 1.0));
  const bool front_off = !down[0] && !down[1] && std::abs(pitch) >= cfg_.rear_pitch;
  if (front_off && !front_up_) front_off_ = t;
  front_up_ = front_off;
  if (front_off && !rearing_ && t - front_off_ >= cfg_.rear_min) {
    rearing_ = true;
    rear_start_ = front_off_;
    ++rears_;
    rear_time_ += t - front_off_;
    if (!first_rear_) first_rear_ = front_off_;
    hind_takeoffs_ = 0;
    hop_in_bout_ = false;
  } else if (rearing_ && front_off) {
    rear_time_ += dt;
  } else if (!front_off) {
    rearing_ = false;
  }

  // hops: in a rear, both hind feet leave the ground twice within hop_period
  const bool hind_down = down[n - 2] || down[n - 1];
  if (rearing_ && hind_down_ && !hind_down) {
    if (hind_takeoffs_ > 0 && t - last_hind_takeoff_ <= cfg_.hop_period && !hop_in_bout_) {
      hop_in_bout_ = true;
      ++hops_;
      if (!first_hop_) first_hop_ = rear_start_;
    }
    ++hind_takeoffs_;
    last_hind_takeoff_ = t;
  }
  hind_down_ = hind_down;
}

void LeggedMetrics::report(MetricsSink& sink) const {
  const auto count = [this](int n) { return legged_ ? std::optional<double>(n) : std::nullopt; };
  sink.number("jumps", count(jumps_));
  sink.number("max_jump_m", legged_ ? std::optional<double>(max_jump_) : std::nullopt);
  sink.number("rears", count(rears_));
  sink.number("rear_s", legged_ ? std::optional<double>(rear_time_) : std::nullopt);
  sink.number("hop_bouts", count(hops_));
  sink.number("first_jump_s", first_jump_);
  sink.number("first_rear_s", first_rear_);
  sink.number("first_hop_s", first_hop_);
}

void LeggedModesConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void LeggedModesConfig::bind(ParamTable& t, const std::string& prefix) {
  const std::string p = prefix + ".";
  t.real(p + "fall_up_z", fall_up_z, {-1, 1}, "-", "fallen: trunk up axis z below this");
  t.real(p + "state_fraction", state_fraction, Range::open_closed(0, 1), "-",
         "fallen: for at least this fraction of the window");
  t.real(p + "rear_s", rear_s, {0, 3600}, "s", "rear: at least this long of the window rearing");
  t.real(p + "phase_tolerance", phase_tolerance, {0, 0.5}, "cycle",
         "a gait: each foot's phase within this of the pattern's");
  t.real(p + "max_stride", max_stride, Range::positive(60), "s", "a gait's longest stride");
  t.real(p + "walk_duty", walk_duty, {0, 1}, "-", "walk: each foot down more than this");
  t.real(p + "phase_lock", phase_lock, {0, 1}, "-",
         "a steady gait (named or not): the footfall phases' lock at least this");
  t.real(p + "min_swing", min_swing, {0, 10}, "s",
         "a foot lifts only after this long off the ground (a bounce is no step)");
  legged.bind(t, p + "legged");
}

namespace {

constexpr const char* kLegged[] = {"fallen", "hop",  "rear", "jump", "rest",  "pronk",
                                   "bound",  "trot", "pace", "walk", "stand", "irregular"};
constexpr const char* kLegged6[] = {"fallen", "hop",      "rear", "jump",  "rest",
                                    "tripod", "tetrapod", "wave", "stand", "irregular"};

// four or six legs: fallen, hops, rears, jumps from LeggedMetrics' events, gaits from footfalls
class LeggedRules final : public ModeRules {
 public:
  LeggedRules(const LeggedModesConfig& cfg, const ModesConfig& modes, std::size_t feet,
              std::size_t steps_per_window)
      : cfg_(cfg),
        move_speed_(modes.move_speed),
        events_(cfg.legged),
        count_(feet == 6 ? 6 : 4),
        usable_(feet == 4 || feet == 6) {
    falls_.feet = count_;
    for (auto& t : falls_.touchdowns) t.reserve(steps_per_window / 2 + 2);
  }
  std::span<const char* const> labels() const override { return LeggedModes::labels(count_); }
  std::span<const char* const> feature_names() const override {
    return count_ == 6 ? std::span<const char* const>(kNames6)
                       : std::span<const char* const>(kNames);
  }
  void step(const Experiment& e, double dt) override {
    events_.observe(e);
    const auto feet = e.robot().feet();
    if (!usable_) return;
    constexpr std::uint32_t kSupport = physics::category::ground | physics::category::obstacle;
    bool any = false;
    for (std::size_t f = 0; f < count_; ++f) {
      // the stance goes on through a short bounce: a foot lifts after min_swing off the ground
      const bool touching = (feet[f]->touching() & kSupport) != 0;
      off_[f] = touching ? 0 : off_[f] + dt;
      const bool down = touching || (down_[f] && off_[f] < cfg_.min_swing);
      if (down && !down_[f]) falls_.touchdowns[f].push_back(e.time());
      down_[f] = down;
      any = any || touching;
      if (down) falls_.duty[f] += dt;
    }
    if (!any) falls_.flight += dt;
    const Mat3 r = e.robot().main_body().pose().rotation;
    const double up = up_axis(r)[2];
    if (up < cfg_.fall_up_z) fallen_ += dt;
    up_sum_ += up * dt;
    pitch_sum_ += std::asin(std::clamp(column(r, 0)[2], -1.0, 1.0)) * dt;
    time_ += dt;
  }
  const char* label(const WindowView& w, std::span<double> out) override {
    // the window's events and states
    const int jumps = events_.jumps() - jumps_, hops = events_.hop_bouts() - hops_;
    const double rear = events_.rear_time() - rear_;
    jumps_ = events_.jumps();
    hops_ = events_.hop_bouts();
    rear_ = events_.rear_time();
    const double span = std::max(time_, 1e-12);
    for (auto& d : falls_.duty) d /= span;
    falls_.flight /= span;
    const Gait gait = read_gait(falls_, cfg_);
    const double feet_down = std::accumulate(falls_.duty.begin(), falls_.duty.end(), 0.0);

    out[0] = up_sum_ / span;
    out[1] = pitch_sum_ / span * 180 / std::numbers::pi;
    out[2] = falls_.flight;
    out[3] = feet_down / static_cast<double>(count_);
    out[4] = gait.stride_s.value_or(std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i + 1 < count_; ++i)
      out[5 + i] = gait.stride_s ? gait.phase[i] : std::numeric_limits<double>::quiet_NaN();
    out[4 + count_] = gait.stride_s ? gait.lock : std::numeric_limits<double>::quiet_NaN();

    // the trunk's net progress over the window: its sway on the legs does not count
    const double travel = w.travel();
    const char* label = "irregular";
    if (fallen_ >= cfg_.state_fraction * span)
      label = "fallen";
    else if (hops > 0)
      label = "hop";
    else if (rear >= cfg_.rear_s)
      label = "rear";
    else if (jumps > 0)
      label = "jump";
    else if (w.rest)
      label = "rest";
    else if (travel >= move_speed_ && gait.label)
      label = gait.label;
    else if (travel < move_speed_ && feet_down >= 0.75 * static_cast<double>(count_))
      label = "stand";
    // a steady gait, named or not: the trunk moving on phase-locked footfalls
    ++windows_;
    if (travel >= move_speed_ && gait.stride_s && gait.lock >= cfg_.phase_lock &&
        label != std::string_view("fallen"))
      ++steady_;

    // the next window starts empty
    for (auto& t : falls_.touchdowns) t.clear();
    falls_.duty.fill(0);
    falls_.flight = fallen_ = up_sum_ = pitch_sum_ = time_ = 0;
    return label;
  }
  void report(MetricsSink& sink) const override {
    events_.report(sink);
    sink.number("steady_gait_fraction",
                windows_ > 0 ? std::optional<double>(static_cast<double>(steady_) / windows_)
                             : std::nullopt);
  }

 private:
  static constexpr const char* kNames[] = {"up_z",     "pitch_deg", "flight",
                                           "duty",     "stride_s",  "phase_fr",
                                           "phase_hl", "phase_hr",  "phase_lock"};
  static constexpr const char* kNames6[] = {"up_z",     "pitch_deg", "flight",    "duty",
                                            "stride_s", "phase_fr",  "phase_ml",  "phase_mr",
                                            "phase_hl", "phase_hr",  "phase_lock"};
  LeggedModesConfig cfg_;
  double move_speed_;
  LeggedMetrics events_;
  Footfalls falls_;
  std::size_t count_;            // feet: 4 or 6
  bool usable_;                  // the body has 4 or 6 feet
  std::array<bool, 6> down_{};   // each foot's stance, bounces shorter than min_swing bridged
  std::array<double, 6> off_{};  // how long each foot has been off the ground, s
  int jumps_ = 0, hops_ = 0;
  int windows_ = 0, steady_ = 0;  // windows labelled, and those with a steady gait
  double rear_ = 0, fallen_ = 0, up_sum_ = 0, pitch_sum_ = 0, time_ = 0;
};

}  // namespace

std::span<const char* const> LeggedModes::labels(std::size_t feet) {
  if (feet == 6) return kLegged6;
  return kLegged;
}

std::unique_ptr<ModeRules> LeggedModes::make(const Experiment& e, const ModesConfig& modes,
                                             const WindowShape& window) const {
  config.validate();
  return std::make_unique<LeggedRules>(config, modes, e.robot().feet().size(), window.steps);
}

}  // namespace playful::sim

// modes.cpp: the modes observer. Every control step it updates the body family's event
// detectors (contacts, flights, rears, rocks); every sample_interval it samples the sensors and
// the body; at the end of each window it computes the generic features, labels the window by the
// family's rules, tried in the order of mode_labels(), and keeps the row for modes.csv.
#include "playful/sim/analysis/modes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string_view>

#include "playful/base/files.hpp"
#include "playful/math.hpp"

namespace playful::sim {

void ModesConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void ModesConfig::bind(ParamTable& t, const std::string& prefix) {
  const std::string p = prefix + ".";
  t.flag(p + "enabled", enabled, "label windows, write modes.csv and metrics.modes");
  t.real(p + "window", window, Range::open_closed(0, 3600), "s", "one label per window");
  t.real(p + "sample_interval", sample_interval, Range::open_closed(0, 10), "s",
         "the sensors and the body are sampled this often");
  t.real(p + "pi_window", pi_window, Range::open_closed(0, 3600), "s",
         "predictive information over the last this long");
  t.real(p + "rest_activity", rest_activity, {0, 10}, "-",
         "rest: sensor RMS deviation over the window below this");
  t.real(p + "rest_speed", rest_speed, {0, 100}, "m/s", "rest: mean ground speed below this");
  t.real(p + "rest_turn", rest_turn, {0, 1000}, "rad/s",
         "rest: the main body's mean angular speed below this");
  t.real(p + "move_speed", move_speed, {0, 100}, "m/s", "moving: mean ground speed at least this");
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
  t.real(p + "purity", purity, {0, 1}, "-", "rolling: the axis's share of |omega| above this");
  t.real(p + "roll_fraction", roll_fraction, {0, 1}, "-",
         "rolling: in at least this fraction of the samples");
  t.real(p + "spin_index", spin_index, {0, 1}, "-", "pirouette: |omega_z| / |omega| above this");
  t.real(p + "spin_rate", spin_rate, {0, 1000}, "rad/s", "pirouette and spin: |omega| at least");
  t.real(p + "curve_kappa", curve_kappa, {0, 1000}, "1/m", "curve: median path curvature");
  t.real(p + "spin_kappa", spin_kappa, {0, 1e6}, "1/m",
         "spin: turning this tightly even if the centre moves");
  t.real(p + "wall_fraction", wall_fraction, {0, 1}, "-",
         "wall: touching a wall this fraction of the window");
  t.real(p + "drift_m", drift_m, {0, 100}, "m", "drift: moved this far in the window");
  rocking.bind(t, p + "rocking");
  t.check([this, p] {
    if (sample_interval > window)
      throw InputError(p + "sample_interval: " + format_real(sample_interval) + " is longer than " +
                       p + "window (" + format_real(window) + ")");
  });
}

namespace {

using physics::BodyFamily;

constexpr const char* kLegged[] = {"fallen", "hop",  "rear", "jump", "rest",  "pronk",
                                   "bound",  "trot", "pace", "walk", "stand", "irregular"};
constexpr const char* kLegged6[] = {"fallen", "hop",      "rear", "jump",  "rest",
                                    "tripod", "tetrapod", "wave", "stand", "irregular"};
constexpr const char* kSnake[] = {"jump", "hurl", "coiled", "rest", "wave", "irregular"};
constexpr const char* kSphere[] = {"rest",    "roll_x+", "roll_x-",   "roll_y+", "roll_y-",
                                   "roll_z+", "roll_z-", "pirouette", "curve",   "irregular"};
constexpr const char* kWheeled[] = {"wall", "rest", "spin", "straight", "curve", "irregular"};
constexpr const char* kStamper[] = {"rest", "rock", "stamp", "drift", "irregular"};
constexpr const char* kOther[] = {"rest", "irregular"};

// the index of a label in a family's list
int label_index(BodyFamily f, std::size_t feet, const char* label) {
  const auto labels = mode_labels(f, feet);
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (std::string_view(labels[i]) == label) return static_cast<int>(i);
  return static_cast<int>(labels.size()) - 1;
}

// a ground-plane speed
double ground_speed(const Vec3& v) { return std::hypot(v[0], v[1]); }

// the median of a buffer's first k values (reordered in place); 0 for none
double median_of(std::vector<double>& v, std::size_t k) {
  if (k == 0) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k / 2),
                   v.begin() + static_cast<std::ptrdiff_t>(k));
  return v[k / 2];
}

// the most features a family adds to a row of modes.csv
constexpr std::size_t kMaxFeatures = 12;

// what a family sees of one window when it labels it
struct WindowView {
  const GenericFeatures& generic;
  std::span<const double> phase;  // per channel at the dominant frequency, rad
  double speed;                   // mean ground speed of the main body, m/s
  double turn;                    // mean |angular velocity| of the main body, rad/s
  double displacement;            // start to end, in the ground plane, m
  double seconds;                 // the window's length, s
  bool rest;                      // the sensors and the main body hardly moved
  // the net progress over the window, m/s: sway or wobble on the way does not count
  double travel() const { return displacement / std::max(seconds, 1e-12); }
};

// one body family's rules: events every step, state every sample, a label every window
class Family {
 public:
  virtual ~Family() = default;
  // the family's columns in modes.csv
  virtual std::span<const char* const> feature_names() const = 0;
  // every control step (dt: since the last)
  virtual void step(const Experiment&, double /*dt*/) {}
  // every sample (dt: since the last sample)
  virtual void sample(const Experiment&, double /*dt*/) {}
  // the label of the window (one of mode_labels(family)), its features written to `out`; then
  // the window's own state is cleared
  virtual const char* label(const WindowView& w, std::span<double> out) = 0;
  // the family's counts, under metrics.modes
  virtual void report(MetricsSink&) const {}
};

class OtherFamily : public Family {
 public:
  std::span<const char* const> feature_names() const override { return {}; }
  const char* label(const WindowView& w, std::span<double>) override {
    return w.rest ? "rest" : "irregular";
  }
};

// four or six legs: fallen, hops, rears, jumps from LeggedMetrics' events, gaits from footfalls
class LeggedFamily : public Family {
 public:
  LeggedFamily(const ModesConfig& cfg, std::size_t feet, std::size_t steps_per_window)
      : cfg_(cfg), events_(cfg.legged), count_(feet == 6 ? 6 : 4), usable_(feet == 4 || feet == 6) {
    falls_.feet = count_;
    for (auto& t : falls_.touchdowns) t.reserve(steps_per_window / 2 + 2);
  }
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
    else if (travel >= cfg_.move_speed && gait.label)
      label = gait.label;
    else if (travel < cfg_.move_speed && feet_down >= 0.75 * static_cast<double>(count_))
      label = "stand";
    // a steady gait, named or not: the trunk moving on phase-locked footfalls
    ++windows_;
    if (travel >= cfg_.move_speed && gait.stride_s && gait.lock >= cfg_.phase_lock &&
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
  const ModesConfig& cfg_;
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

// a chain of segments: flights, hurls of the centre, coiling, travelling waves in the joints
class SnakeFamily : public Family {
 public:
  SnakeFamily(const Experiment& e, const ModesConfig& cfg, std::size_t samples_per_window)
      : cfg_(cfg), speeds_(samples_per_window + 1), last_speeds_(samples_per_window + 1) {
    const auto parts = e.robot().parts();
    double total = 0;
    for (const auto* b : parts) total += b->mass();
    for (const auto* b : parts) weights_.push_back(total > 0 ? b->mass() / total : 0);
    // joints whose sensors alternate yaw and pitch are compared with the next of their kind
    const auto& names = e.robot().sensor_names();
    stride_ = names.size() > 1 && names[1].starts_with("pitch") ? 2 : 1;
  }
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
  const ModesConfig& cfg_;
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

// the sphere: the body axis it rolls about, pirouettes, curved paths
class SphereFamily : public Family {
 public:
  SphereFamily(const ModesConfig& cfg, std::size_t samples_per_window)
      : cfg_(cfg), kappa_(samples_per_window + 1) {}
  std::span<const char* const> feature_names() const override { return kNames; }
  void sample(const Experiment& e, double dt) override {
    const physics::Body& shell = e.robot().main_body();
    const Mat3 r = shell.pose().rotation;
    const Vec3 w = shell.angular_velocity();
    const Vec3 v = shell.linear_velocity();
    // the angular velocity in the shell's own frame: the axis with the largest share
    const double wn = norm(w);
    std::size_t axis = 0;
    double top = 0;
    for (std::size_t j = 0; j < 3; ++j) {
      const double wj = dot(column(r, j), w);
      if (std::abs(wj) > std::abs(top)) {
        top = wj;
        axis = j;
      }
    }
    const double purity = std::abs(top) / (wn + 1e-9);
    purity_sum_ += purity;
    if (purity > cfg_.purity && wn >= cfg_.spin_rate) ++codes_[2 * axis + (top < 0 ? 1 : 0)];
    spin_sum_ += std::abs(w[2]) / (wn + 1e-9);
    omega_sum_ += wn;
    // the path's curvature |v x a| / |v|^3 in the ground plane, while it moves
    if (has_last_ && dt > 0 && ground_speed(v) >= cfg_.move_speed && count_ < kappa_.size()) {
      const double ax = (v[0] - last_v_[0]) / dt, ay = (v[1] - last_v_[1]) / dt;
      const double s = ground_speed(v);
      kappa_[count_++] = std::abs(v[0] * ay - v[1] * ax) / (s * s * s);
    }
    last_v_ = v;
    has_last_ = true;
    ++samples_;
  }
  const char* label(const WindowView& w, std::span<double> out) override {
    const double k = std::max<double>(static_cast<double>(samples_), 1);
    const auto best = std::max_element(codes_.begin(), codes_.end()) - codes_.begin();
    const double share = codes_[static_cast<std::size_t>(best)] / k;
    const double spin = spin_sum_ / k, omega = omega_sum_ / k;
    const double kappa = median_of(kappa_, count_);
    out[0] = purity_sum_ / k;
    out[1] = share;
    out[2] = spin;
    out[3] = omega;
    out[4] = count_ > 0 ? kappa : std::numeric_limits<double>::quiet_NaN();
    static constexpr const char* kRolls[] = {"roll_x+", "roll_x-", "roll_y+",
                                             "roll_y-", "roll_z+", "roll_z-"};
    const char* label = "irregular";
    const bool moving = w.speed >= cfg_.move_speed;
    // on the spot: the window's net progress, not its path, so a shell that spins about the
    // vertical while its centre wobbles round a small circle (the masses' swing) pirouettes
    const bool on_the_spot = w.travel() < cfg_.move_speed;
    if (w.rest)
      label = "rest";
    else if (on_the_spot && spin > cfg_.spin_index && omega >= cfg_.spin_rate)
      label = "pirouette";
    else if (moving && share >= cfg_.roll_fraction)
      label = kRolls[best];
    else if (moving && count_ > 0 && kappa >= cfg_.curve_kappa)
      label = "curve";
    if (!w.rest) {
      moving_purity_ += purity_sum_;
      moving_samples_ += samples_;
    }
    codes_.fill(0);
    purity_sum_ = spin_sum_ = omega_sum_ = 0;
    count_ = samples_ = 0;
    return label;
  }
  void report(MetricsSink& sink) const override {
    sink.number("mean_purity", moving_samples_ > 0
                                   ? std::optional<double>(moving_purity_ / moving_samples_)
                                   : std::nullopt);
  }

 private:
  static constexpr const char* kNames[] = {"purity", "axis_share", "spin_index", "omega",
                                           "curvature"};
  const ModesConfig& cfg_;
  std::array<int, 6> codes_{};
  std::vector<double> kappa_;
  std::size_t count_ = 0, samples_ = 0, moving_samples_ = 0;
  Vec3 last_v_{0, 0, 0};
  bool has_last_ = false;
  double purity_sum_ = 0, spin_sum_ = 0, omega_sum_ = 0, moving_purity_ = 0;
};

// wheels: along walls, spinning on the spot, straight runs and curves
class WheeledFamily : public Family {
 public:
  explicit WheeledFamily(const ModesConfig& cfg) : cfg_(cfg) {}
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
    const bool moving = w.speed >= cfg_.move_speed;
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
  const ModesConfig& cfg_;
  double yaw_sum_ = 0, wall_ = 0, time_ = 0;
  std::size_t samples_ = 0;
};

// the stamper: stamps and rocks from RockingMetrics' events, drifts over the ground
class StamperFamily : public Family {
 public:
  explicit StamperFamily(const ModesConfig& cfg) : cfg_(cfg), events_(cfg.rocking) {}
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
  const ModesConfig& cfg_;
  RockingMetrics events_;
  int rocks_ = 0, stamps_ = 0;
  double roll_sq_ = 0, time_ = 0;
};

// a sink that puts "modes." before every name
class PrefixSink : public MetricsSink {
 public:
  PrefixSink(MetricsSink& sink, std::string prefix) : sink_(sink), prefix_(std::move(prefix)) {}
  void number(const std::string& name, std::optional<double> v) override {
    sink_.number(prefix_ + name, v);
  }
  void numbers(const std::string& name, std::span<const std::optional<double>> vs) override {
    sink_.numbers(prefix_ + name, vs);
  }

 private:
  MetricsSink& sink_;
  std::string prefix_;
};

}  // namespace

std::span<const char* const> mode_labels(BodyFamily family, std::size_t feet) {
  switch (family) {
    case BodyFamily::legged:
      if (feet == 6) return kLegged6;
      return kLegged;
    case BodyFamily::snake:
      return kSnake;
    case BodyFamily::sphere:
      return kSphere;
    case BodyFamily::wheeled:
      return kWheeled;
    case BodyFamily::stamper:
      return kStamper;
    case BodyFamily::other:
      break;
  }
  return kOther;
}

// one labelled window
struct Row {
  double start = 0;
  int label = 0;
  GenericFeatures generic;
  double speed = 0;
  std::array<double, kMaxFeatures> features{};
};

struct ModesObserver::Impl {
  ModesConfig cfg;
  BodyFamily family;
  std::size_t feet = 0;  // the body's feet()
  std::unique_ptr<Family> rules;
  std::size_t n = 0;
  std::size_t stride = 1;          // control steps per sample
  std::size_t window_steps = 0;    // control steps per window
  std::size_t window_samples = 0;  // samples per window
  double window_s = 0;             // its length, s
  std::size_t ring_size = 0;       // samples kept for the PI estimate
  double sample_dt = 0;
  std::vector<double> ring;  // ring_size x n
  std::size_t ring_head = 0, ring_filled = 0;
  std::vector<double> ordered;  // ring_size x n, oldest first
  std::vector<double> phase;    // n
  std::unique_ptr<FeatureWorkspace> features;
  std::vector<Row> rows;
  const char* last_label = nullptr;  // the last window's, kept past the rows' capacity
  // the current window
  std::size_t steps = 0, samples = 0;
  double window_start = 0, last_step = 0, last_sample = 0, path = 0, turn_sum = 0;
  Vec3 start_pos{0, 0, 0}, last_pos{0, 0, 0};
  bool started = false;

  Impl(const Experiment& e, const ModesConfig& c, double simtime_s)
      : cfg(c),
        family(e.robot().family()),
        feet(e.robot().feet().size()),
        n(e.robot().sensor_count()) {
    cfg.validate();
    const double period = e.control_period();
    // a window is a whole number of control steps, sampled every `stride` of them
    const auto steps_of = [period](double s) {
      return std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(s / period)));
    };
    stride = steps_of(cfg.sample_interval);
    sample_dt = static_cast<double>(stride) * period;
    window_steps = std::max(steps_of(cfg.window), 4 * stride);
    window_samples = window_steps / stride;
    window_s = static_cast<double>(window_steps) * period;
    ring_size =
        std::max(window_samples, static_cast<std::size_t>(std::lround(cfg.pi_window / sample_dt)));
    ring.assign(ring_size * n, 0.0);
    ordered.assign(ring_size * n, 0.0);
    phase.assign(n, 0.0);
    features = std::make_unique<FeatureWorkspace>(n, window_samples, ring_size);
    const std::size_t steps_per_window = window_steps;
    switch (family) {
      case BodyFamily::legged:
        rules = std::make_unique<LeggedFamily>(cfg, feet, steps_per_window);
        break;
      case BodyFamily::snake:
        rules = std::make_unique<SnakeFamily>(e, cfg, window_samples);
        break;
      case BodyFamily::sphere:
        rules = std::make_unique<SphereFamily>(cfg, window_samples);
        break;
      case BodyFamily::wheeled:
        rules = std::make_unique<WheeledFamily>(cfg);
        break;
      case BodyFamily::stamper:
        rules = std::make_unique<StamperFamily>(cfg);
        break;
      case BodyFamily::other:
        rules = std::make_unique<OtherFamily>();
        break;
    }
    if (rules->feature_names().size() > kMaxFeatures)
      throw std::logic_error("modes: a family has more features than a row holds");
    rows.reserve(static_cast<std::size_t>(std::max(0.0, simtime_s) / window_s) + 2);
  }

  // the samples of the ring, oldest first, the last `k` of them
  std::span<const double> last_samples(std::size_t k) {
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t slot = (ring_head + ring_size - k + i) % ring_size;
      std::copy_n(ring.begin() + static_cast<std::ptrdiff_t>(slot * n), n,
                  ordered.begin() + static_cast<std::ptrdiff_t>(i * n));
    }
    return {ordered.data(), k * n};
  }

  // a sample: the sensors into the ring, the main body's path, the family's state
  void take_sample(const Experiment& e, double t) {
    const auto x = e.sensors();
    std::copy(x.begin(), x.end(), ring.begin() + static_cast<std::ptrdiff_t>(ring_head * n));
    ring_head = (ring_head + 1) % ring_size;
    ring_filled = std::min(ring_filled + 1, ring_size);
    const Vec3 p = e.robot().main_body().position();
    path += std::hypot(p[0] - last_pos[0], p[1] - last_pos[1]);
    last_pos = p;
    turn_sum += norm(e.robot().main_body().angular_velocity());
    rules->sample(e, t - last_sample);
    last_sample = t;
    ++samples;
  }

  void close_window(const Experiment& e) {
    Row row;
    row.start = window_start;
    const double seconds = e.time() - window_start;
    // the generic features: spectrum and dimension over the window, PI over the longer span
    row.generic = features->window(last_samples(window_samples), window_samples, sample_dt, phase);
    const std::size_t pi_k = std::min(ring_filled, ring_size);
    row.generic.pi_nats = features->predictive_information(last_samples(pi_k), pi_k);
    row.generic.unstable = e.inspectable() ? e.inspectable()->unstable_modes().value_or(-1) : -1;
    row.speed = seconds > 0 ? path / seconds : 0;
    const Vec3 end = e.robot().main_body().position();
    const double turn = samples > 0 ? turn_sum / static_cast<double>(samples) : 0;
    const bool rest = row.generic.activity < cfg.rest_activity && row.speed < cfg.rest_speed &&
                      turn < cfg.rest_turn;
    const WindowView view{row.generic,
                          phase,
                          row.speed,
                          turn,
                          std::hypot(end[0] - start_pos[0], end[1] - start_pos[1]),
                          seconds,
                          rest};
    // the family labels every window (and clears its state)
    const char* label = rules->label(view, row.features);
    row.label = label_index(family, feet, label);
    last_label = mode_labels(family, feet)[static_cast<std::size_t>(row.label)];
    if (rows.size() < rows.capacity()) rows.push_back(row);
    // the next window
    window_start = e.time();
    start_pos = end;
    path = turn_sum = 0;
    steps = samples = 0;
  }
};

ModesObserver::ModesObserver(const Experiment& e, const ModesConfig& config, double simtime_s)
    : impl_(std::make_unique<Impl>(e, config, simtime_s)) {}

ModesObserver::~ModesObserver() = default;

physics::BodyFamily ModesObserver::family() const { return impl_->family; }

void ModesObserver::observe(const Experiment& e) {
  Impl& m = *impl_;
  const double t = e.time();
  if (!m.started) {
    m.started = true;
    m.window_start = m.last_step = m.last_sample = t - e.control_period();
    m.start_pos = m.last_pos = e.robot().main_body().position();
  }
  m.rules->step(e, t - m.last_step);
  m.last_step = t;
  ++m.steps;
  if (m.steps % m.stride == 0) m.take_sample(e, t);
  if (m.steps == m.window_steps) m.close_window(e);
}

const char* ModesObserver::last_label() const { return impl_->last_label; }

std::vector<std::string> ModesObserver::labels() const {
  const auto names = mode_labels(impl_->family, impl_->feet);
  std::vector<std::string> out;
  for (const auto& r : impl_->rows) out.emplace_back(names[static_cast<std::size_t>(r.label)]);
  return out;
}

std::string ModesObserver::label_at(double time_s) const {
  const auto names = mode_labels(impl_->family, impl_->feet);
  for (const auto& r : impl_->rows)
    if (time_s >= r.start && time_s < r.start + impl_->window_s)
      return names[static_cast<std::size_t>(r.label)];
  return {};
}

void ModesObserver::report(MetricsSink& out) const {
  const Impl& m = *impl_;
  PrefixSink sink(out, "modes.");
  const auto names = mode_labels(m.family, m.feet);
  const std::size_t k = names.size(), w = m.rows.size();
  const double window_s = m.window_s;
  sink.number("window_s", window_s);
  sink.number("windows", static_cast<double>(w));

  // fractions, first appearance and mean dwell (runs of one label) per label
  std::vector<double> count(k, 0), runs(k, 0);
  std::vector<std::optional<double>> first(k);
  for (std::size_t i = 0; i < w; ++i) {
    const auto l = static_cast<std::size_t>(m.rows[i].label);
    count[l] += 1;
    if (!first[l]) first[l] = m.rows[i].start;
    if (i == 0 || m.rows[i - 1].label != m.rows[i].label) runs[l] += 1;
  }
  for (std::size_t l = 0; l < k; ++l) {
    const std::string name = names[l];
    sink.number("fractions." + name,
                w > 0 ? std::optional<double>(count[l] / static_cast<double>(w)) : std::nullopt);
    sink.number("dwell_s." + name,
                runs[l] > 0 ? std::optional<double>(count[l] / runs[l] * window_s) : std::nullopt);
    sink.number("first_s." + name, first[l]);
  }

  // switches: changes between labels that persist for at least two windows (runs of one
  // window are passed over)
  int switches = 0, kept = -1;
  for (std::size_t i = 0, j = 0; i < w; i = j) {
    while (j < w && m.rows[j].label == m.rows[i].label) ++j;
    if (j - i < 2) continue;
    if (kept >= 0 && kept != m.rows[i].label) ++switches;
    kept = m.rows[i].label;
  }
  const double minutes = static_cast<double>(w) * window_s / 60;
  sink.number("switches_per_min",
              minutes > 0 ? std::optional<double>(switches / minutes) : std::nullopt);

  // the generic features over the run
  auto mean = [&](auto field) -> std::optional<double> {
    if (w == 0) return std::nullopt;
    double s = 0;
    for (const auto& r : m.rows) s += field(r);
    return s / static_cast<double>(w);
  };
  sink.number("mean_dominant_hz", mean([](const Row& r) { return r.generic.dominant_hz; }));
  sink.number("mean_participation", mean([](const Row& r) { return r.generic.participation; }));
  sink.number("mean_pi_nats", mean([](const Row& r) { return r.generic.pi_nats; }));
  const bool has_l = w > 0 && m.rows.front().generic.unstable >= 0;
  sink.number("mean_unstable",
              has_l ? mean([](const Row& r) { return static_cast<double>(r.generic.unstable); })
                    : std::nullopt);
  m.rules->report(sink);
}

void ModesObserver::write_csv(const std::filesystem::path& folder) const {
  const Impl& m = *impl_;
  const auto names = mode_labels(m.family, m.feet);
  std::string text =
      "start_s,label,activity,speed_mps,dominant_hz,dominant_amp,sync,participation,pi_nats,"
      "unstable";
  const auto extra = m.rules->feature_names();
  for (const char* f : extra) text += std::string(",") + f;
  text += '\n';
  char buf[32];
  auto put = [&](double v) {
    text += ',';
    if (std::isfinite(v)) {
      std::snprintf(buf, sizeof buf, "%.6g", v);
      text += buf;
    }
  };
  for (const auto& r : m.rows) {
    std::snprintf(buf, sizeof buf, "%.6g", r.start);
    text += buf;
    text += ',';
    text += names[static_cast<std::size_t>(r.label)];
    put(r.generic.activity);
    put(r.speed);
    put(r.generic.dominant_hz);
    put(r.generic.dominant_amp);
    put(r.generic.sync);
    put(r.generic.participation);
    put(r.generic.pi_nats);
    put(r.generic.unstable);
    for (std::size_t i = 0; i < extra.size(); ++i) put(r.features[i]);
    text += '\n';
  }
  base::write_file_atomically(folder / "modes.csv", text);
}

}  // namespace playful::sim

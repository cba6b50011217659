#include "playful/robots/sphere/modes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "playful/math.hpp"
#include "playful/sim/core/experiment.hpp"

namespace playful::sim {

void SphereModesConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void SphereModesConfig::bind(ParamTable& t, const std::string& prefix) {
  const std::string p = prefix + ".";
  t.real(p + "purity", purity, {0, 1}, "-", "rolling: the axis's share of |omega| above this");
  t.real(p + "roll_fraction", roll_fraction, {0, 1}, "-",
         "rolling: in at least this fraction of the samples");
  t.real(p + "spin_index", spin_index, {0, 1}, "-", "pirouette: |omega_z| / |omega| above this");
  t.real(p + "spin_rate", spin_rate, {0, 1000}, "rad/s", "pirouette: |omega| at least");
  t.real(p + "curve_kappa", curve_kappa, {0, 1000}, "1/m", "curve: median path curvature");
}

namespace {

constexpr const char* kSphere[] = {"rest",    "roll_x+", "roll_x-",   "roll_y+", "roll_y-",
                                   "roll_z+", "roll_z-", "pirouette", "curve",   "irregular"};

// the sphere: the body axis it rolls about, pirouettes, curved paths
class SphereRules final : public ModeRules {
 public:
  SphereRules(const SphereModesConfig& cfg, double move_speed, std::size_t samples_per_window)
      : cfg_(cfg), move_speed_(move_speed), kappa_(samples_per_window + 1) {}
  std::span<const char* const> labels() const override { return kSphere; }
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
    if (has_last_ && dt > 0 && ground_speed(v) >= move_speed_ && count_ < kappa_.size()) {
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
    const bool moving = w.speed >= move_speed_;
    // on the spot: the window's net progress, not its path, so a shell that spins about the
    // vertical while its centre wobbles round a small circle (the masses' swing) pirouettes
    const bool on_the_spot = w.travel() < move_speed_;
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
  SphereModesConfig cfg_;
  double move_speed_;
  std::array<int, 6> codes_{};
  std::vector<double> kappa_;
  std::size_t count_ = 0, samples_ = 0, moving_samples_ = 0;
  Vec3 last_v_{0, 0, 0};
  bool has_last_ = false;
  double purity_sum_ = 0, spin_sum_ = 0, omega_sum_ = 0, moving_purity_ = 0;
};

}  // namespace

std::unique_ptr<ModeRules> SphereModes::make(const Experiment&, const ModesConfig& modes,
                                             const WindowShape& window) const {
  config.validate();
  return std::make_unique<SphereRules>(config, modes.move_speed, window.samples);
}

}  // namespace playful::sim

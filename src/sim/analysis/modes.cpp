// modes.cpp: the modes observer. Every control step it hands the step to the body's rules
// (contacts, flights, rears, rocks); every sample_interval it samples the sensors and the body;
// at the end of each window it computes the generic features, has the rules label the window
// and keeps the row for modes.csv.
#include "playful/sim/analysis/modes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "playful/base/files.hpp"
#include "playful/math.hpp"
#include "playful/sim/core/experiment.hpp"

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
  t.check([this, p] {
    if (sample_interval > window)
      throw InputError(p + "sample_interval: " + format_real(sample_interval) + " is longer than " +
                       p + "window (" + format_real(window) + ")");
  });
}

double median_of(std::vector<double>& v, std::size_t k) {
  if (k == 0) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k / 2),
                   v.begin() + static_cast<std::ptrdiff_t>(k));
  return v[k / 2];
}

namespace {

// rest, or irregular: the rules of a body without its own
class GenericRules final : public ModeRules {
 public:
  std::span<const char* const> labels() const override { return kLabels; }
  std::span<const char* const> feature_names() const override { return {}; }
  const char* label(const WindowView& w, std::span<double>) override {
    return w.rest ? "rest" : "irregular";
  }

 private:
  static constexpr const char* kLabels[] = {"rest", "irregular"};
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

std::unique_ptr<ModeRules> GenericModes::make(const Experiment&, const ModesConfig&,
                                              const WindowShape&) const {
  return std::make_unique<GenericRules>();
}

// one labelled window
struct Row {
  double start = 0;
  int label = 0;
  GenericFeatures generic;
  double speed = 0;
  std::array<double, kMaxModeFeatures> features{};
};

struct ModesObserver::Impl {
  ModesConfig cfg;
  std::string kind;  // the rules' kind
  std::unique_ptr<ModeRules> rules;
  std::span<const char* const> names;  // the rules' labels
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

  Impl(const Experiment& e, const ModesConfig& c, double simtime_s, const ModeRulesKind& kind_of)
      : cfg(c), kind(kind_of.name()), n(e.robot().sensor_count()) {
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
    rules = kind_of.make(e, cfg, {window_steps, window_samples, window_s});
    names = rules->labels();
    if (rules->feature_names().size() > kMaxModeFeatures)
      throw std::logic_error("modes: rules with more features than a row holds");
    rows.reserve(static_cast<std::size_t>(std::max(0.0, simtime_s) / window_s) + 2);
  }

  // the index of a label among the rules' labels (the last, irregular, for an unknown one)
  int label_index(const char* label) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (std::string_view(names[i]) == label) return static_cast<int>(i);
    return static_cast<int>(names.size()) - 1;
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
    // the rules label every window (and clear their state)
    const char* label = rules->label(view, row.features);
    row.label = label_index(label);
    last_label = names[static_cast<std::size_t>(row.label)];
    if (rows.size() < rows.capacity()) rows.push_back(row);
    // the next window
    window_start = e.time();
    start_pos = end;
    path = turn_sum = 0;
    steps = samples = 0;
  }
};

ModesObserver::ModesObserver(const Experiment& e, const ModesConfig& config, double simtime_s,
                             const ModeRulesKind& rules)
    : impl_(std::make_unique<Impl>(e, config, simtime_s, rules)) {}

ModesObserver::~ModesObserver() = default;

std::span<const char* const> ModesObserver::mode_labels() const { return impl_->names; }

const std::string& ModesObserver::rules() const { return impl_->kind; }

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
  const auto names = impl_->names;
  std::vector<std::string> out;
  for (const auto& r : impl_->rows) out.emplace_back(names[static_cast<std::size_t>(r.label)]);
  return out;
}

std::string ModesObserver::label_at(double time_s) const {
  const auto names = impl_->names;
  for (const auto& r : impl_->rows)
    if (time_s >= r.start && time_s < r.start + impl_->window_s)
      return names[static_cast<std::size_t>(r.label)];
  return {};
}

void ModesObserver::report(MetricsSink& out) const {
  const Impl& m = *impl_;
  PrefixSink sink(out, "modes.");
  const auto names = m.names;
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
  const auto names = m.names;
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

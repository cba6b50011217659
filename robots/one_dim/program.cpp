// program.cpp: the one_dim program's set-up: the paper's first claim in its simplest form. The
// one-dimensional loop x_{t+1} = y_t + noise with y = tanh(c x + h) starts subcritical
// (c0 = 0.1): the loop rests at noise level. Learning by the time loop error raises c past 1,
// where rest loses stability, and the amplitude of x grows by itself. It has no physics world: it
// runs control::run_one_dim and writes its own table through Run::write_outputs.
#include <chrono>
#include <optional>
#include <stdexcept>

#include "playful/control/homeokinesis.hpp"
#include "playful/errors.hpp"
#include "playful/sim/app/setup.hpp"

namespace {

using namespace playful;
using namespace playful::sim;

class OneDim final : public ProgramSetup {
 public:
  void bind(Program& program) override {
    program_ = &program;
    loop_.bind(program.params(), "one_dim");
    brain_.bind(program.params(), "brain.homeokinesis");
    program.params().renamed_prefix("controller.", "brain.homeokinesis.");
    program.params().integer("one_dim.record_every", record_every_, {1, 1000000}, "steps",
                             "steps between rows of series.csv");
  }
  bool has_world() const override { return false; }
  Assembly build(std::uint64_t) const override {
    throw std::logic_error("one_dim has no physics world to build");
  }
  int run(Run& run) const override;

 private:
  Program* program_ = nullptr;  // the program bound to, for its metrics settings
  control::OneDimConfig loop_;
  control::HomeokinesisConfig brain_ = control::one_dim_controller_config();
  int record_every_ = 50;
};

int OneDim::run(Run& run) const {
  // --simtime in steps of the loop's own period
  control::OneDimConfig loop = loop_;
  loop.steps = run.simtime().steps(loop.step_time);
  if (loop.steps == 0)
    throw InputError("--simtime: '" + run.simtime().text() + "' is less than one step");
  const auto start = std::chrono::steady_clock::now();
  const auto samples =
      control::run_one_dim(loop, brain_, run.seed(), static_cast<std::uint64_t>(record_every_));
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double total = static_cast<double>(loop.steps) * loop.step_time;
  if (samples.empty())
    throw InputError("--simtime: '" + run.simtime().text() + "' is shorter than one row (" +
                     "one_dim.record_every " + std::to_string(record_every_) + " steps)");

  // the table; when c first passed 1; the errors averaged over the last window (metrics.*)
  std::vector<std::vector<double>> rows;
  std::optional<double> passed;
  double e_sum = 0, xi_sum = 0, in_window = 0;
  for (const auto& s : samples) {
    const double t = static_cast<double>(s.step) * loop.step_time;
    rows.push_back(
        {static_cast<double>(s.step), t, s.c, s.h, s.amplitude_rms, s.noise_rms, s.E, s.xi});
    if (!passed && s.c > 1) passed = static_cast<double>(s.step);
    if (t > total - program_->metrics().last_window) {
      e_sum += s.E_mean;
      xi_sum += s.xi_mean;
      in_window += 1;
    }
  }
  const auto& last = samples.back();
  auto metrics = [&](MetricsSink& m) {
    m.number("c_final", last.c);
    m.number("h_final", last.h);
    m.number("amplitude_rms_final", last.amplitude_rms);
    m.number("noise_rms", last.noise_rms);
    m.number("amplitude_gain", last.noise_rms > 0
                                   ? std::optional<double>(last.amplitude_rms / last.noise_rms)
                                   : std::nullopt);
    m.number("step_c_passed_1", passed);
    m.number("mean_tle_last_min", e_sum / in_window);
    m.number("mean_model_error_last_min", xi_sum / in_window);
  };
  const std::string series = run.series_source();
  const std::string plot =
      "set datafile separator ','\nset terminal pngcairo size 1000,600 noenhanced\nset grid\n"
      "set output 'one_dim.png'\nset title 'one-dimensional loop: feedback c and amplitude of "
      "x'\n"
      "set xlabel 'step'\nset ylabel 'c'\nset y2label 'RMS of x'\nset y2tics\n"
      "plot " +
      series + " using 1:3 with lines lw 2 title 'c', " + series +
      " using 1:5 axes x1y2 with lines title 'RMS x', " + series +
      " using 1:6 axes x1y2 with lines title 'RMS noise'\n";
  return run.write_outputs({"step", "t", "c", "h", "amplitude_rms", "noise_rms", "E", "xi_norm"},
                           rows, total, loop.steps, wall, metrics, plot);
}

std::unique_ptr<ProgramSetup> one_dim() { return std::make_unique<OneDim>(); }

}  // namespace

PLAYFUL_PROGRAM(one_dim, "the one-dimensional homeokinetic loop x' = tanh(c x + h) + noise",
                "20000steps", one_dim);

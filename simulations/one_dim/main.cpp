// one_dim: the paper's first claim in its simplest form. The one-dimensional loop
// x_{t+1} = y_t + noise with y = tanh(c x + h) starts subcritical (c0 = 0.1): the loop rests at
// noise level. Learning by the time loop error raises c past 1, where rest loses stability, and
// the amplitude of x grows by itself.
#include <chrono>
#include <cmath>
#include <playful/playful.hpp>

int main(int argc, char** argv) {
  using namespace playful;
  sim::Program program(
      "one_dim", "the one-dimensional homeokinetic loop x' = tanh(c x + h) + noise", "20000steps");
  control::OneDimConfig loop;
  control::HomeokinesisConfig brain = control::one_dim_controller_config();
  int record_every = 50;
  loop.bind(program.params(), "one_dim");
  brain.bind(program.params(), "controller");
  program.params().integer("one_dim.record_every", record_every, {1, 1000000}, "steps",
                           "steps between rows of series.csv");

  return program.main(argc, argv, [&](sim::Run& run) {
    // --simtime in steps of the loop's own period
    loop.steps = run.simtime().steps(loop.step_time);
    if (loop.steps == 0)
      throw InputError("--simtime: '" + run.simtime().text() + "' is less than one step");
    const auto start = std::chrono::steady_clock::now();
    const auto samples =
        control::run_one_dim(loop, brain, run.seed(), static_cast<std::uint64_t>(record_every));
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double total = static_cast<double>(loop.steps) * loop.step_time;
    if (samples.empty())
      throw InputError("--simtime: '" + run.simtime().text() + "' is shorter than one row (" +
                       "one_dim.record_every " + std::to_string(record_every) + " steps)");

    // the table; when c first passed 1; the errors averaged over the last window (metrics.*)
    std::vector<std::vector<double>> rows;
    std::optional<double> passed;
    double e_sum = 0, xi_sum = 0, in_window = 0;
    for (const auto& s : samples) {
      const double t = static_cast<double>(s.step) * loop.step_time;
      rows.push_back(
          {static_cast<double>(s.step), t, s.c, s.h, s.amplitude_rms, s.noise_rms, s.E, s.xi});
      if (!passed && s.c > 1) passed = static_cast<double>(s.step);
      if (t > total - program.metrics().last_window) {
        e_sum += s.E_mean;
        xi_sum += s.xi_mean;
        in_window += 1;
      }
    }
    const auto& last = samples.back();
    auto metrics = [&](sim::MetricsSink& m) {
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
  });
}

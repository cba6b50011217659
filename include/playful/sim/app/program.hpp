// program.hpp: the shared command line and run driver of every experiment program. A program
// binds its config structs to params(), then hands main() a function that builds the world,
// robot, controller and arena and calls Run::execute.
//
//   playful::sim::Program program("dog_barriers", "the dog in the barrier arena", "10m");
//   DogConfig dog; dog.bind(program.params(), "dog");
//   return program.main(argc, argv, [&](playful::sim::Run& run) { ...; run.execute(experiment); });
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "playful/params.hpp"
#include "playful/render/config.hpp"
#include "playful/render/overlay.hpp"
#include "playful/render/video.hpp"
#include "playful/sim/analysis/metrics.hpp"
#include "playful/sim/analysis/modes.hpp"
#include "playful/sim/core/duration.hpp"
#include "playful/sim/core/experiment.hpp"
#include "playful/sim/output/checkpoint.hpp"
#include "playful/sim/output/recorder.hpp"
#include "playful/sim/output/run_options.hpp"

namespace playful::sim {

/// Parses "WxH" into two positive integers; throws InputError naming the text when malformed
/// (the sizes' ranges are render.width's and render.height's).
std::pair<int, int> parse_size(const std::string& text);

/// One run of a program: what the body function gets.
class Run {
 public:
  /// the options
  const RunOptions& options() const { return opts_; }
  /// the seed
  std::uint64_t seed() const { return opts_.seed; }
  /// the output folder (created before the body is called)
  const std::filesystem::path& out() const { return opts_.out; }
  /// the requested run length (--simtime)
  const Duration& simtime() const { return opts_.simtime; }
  /// The series as a gnuplot data source, quoted, for a program's own plot script:
  /// 'series.csv', or '< gzip -dc series.csv.gz' with --series-format csv.gz.
  std::string series_source() const;
  /// adds a metric reported in summary.json (not owned; must live until execute returns)
  void add_metric(Metric& metric) { metrics_.push_back(&metric); }
  /// adds an extra entry to summary.json's "metrics" computed at the end
  void add_metric_function(std::function<void(MetricsSink&)> f) {
    metric_functions_.push_back(std::move(f));
  }
  /// Runs the experiment for --simtime with recording, metrics, frames, video, progress and
  /// summary; returns the exit status. Numerical trouble ends the run with status 3 and
  /// SIGINT/SIGTERM with 130, both with every output still written. With --checkpoint-every it
  /// writes checkpoint.json every so much simulated time; with --resume it first restores the
  /// checkpoint (throws InputError when it does not fit this run) and runs on to --simtime, the
  /// total simulated time.
  int execute(Experiment& experiment);
  /// For programs without a physics world (one_dim): writes `columns` and `rows` as
  /// series.csv (series.csv.gz with --series-format csv.gz), summary.json (with the metrics of
  /// `metrics`), and plot.gp with `plot_script` (gnuplot commands run in the output folder);
  /// returns the exit status (0).
  int write_outputs(const std::vector<std::string>& columns,
                    const std::vector<std::vector<double>>& rows, double simulated_s,
                    std::uint64_t steps, double wall_s,
                    const std::function<void(MetricsSink&)>& metrics,
                    const std::string& plot_script);

 private:
  friend class Program;
  Run(std::string program, RunOptions opts, const ParamTable& params,
      const render::RenderConfig& render, const render::CameraConfig& camera,
      const render::VideoConfig& video, const render::OverlayConfig& overlay,
      const MetricsConfig& metrics, const ModesConfig& modes, const ModeRulesKind& rules)
      : program_(std::move(program)),
        opts_(std::move(opts)),
        params_(params),
        render_(render),
        camera_(camera),
        video_(video),
        overlay_(overlay),
        metrics_config_(metrics),
        modes_config_(modes),
        mode_rules_(rules) {}
  std::string program_;
  RunOptions opts_;
  const ParamTable& params_;
  const render::RenderConfig& render_;
  const render::CameraConfig& camera_;
  const render::VideoConfig& video_;
  const render::OverlayConfig& overlay_;
  const MetricsConfig& metrics_config_;
  const ModesConfig& modes_config_;
  const ModeRulesKind& mode_rules_;
  std::vector<Metric*> metrics_;
  std::vector<std::function<void(MetricsSink&)>> metric_functions_;
  std::optional<Checkpoint> resume_;
  std::chrono::steady_clock::time_point started_;  // when the program's main began
};

/// An experiment program's command line and driver.
class Program {
 public:
  /// `name` names the program and its default output folder; `default_simtime` as for --simtime
  Program(std::string name, std::string description, std::string default_simtime = "60s");
  /// the table every config is bound to (for --set and --params)
  ParamTable& params() { return params_; }
  /// the table, read only
  const ParamTable& params() const { return params_; }
  /// the renderer's settings, bound as "render.*" (--size sets width and height)
  render::RenderConfig& render() { return render_; }
  /// the camera, bound as "camera.*"
  render::CameraConfig& camera() { return camera_; }
  /// the video encoder, bound as "video.*"
  render::VideoConfig& video() { return video_; }
  /// the brain panel of --overlay, bound as "overlay.*"
  render::OverlayConfig& overlay() { return overlay_; }
  /// the standard metrics' settings, bound as "metrics.*"
  MetricsConfig& metrics() { return metrics_; }
  /// the modes observer's settings, bound as "modes.*" (docs/modes.md)
  ModesConfig& modes() { return modes_; }
  /// labels the body's windows with `rules` (not owned; bound under "modes." with the observer's
  /// settings by bind_shared(), so call it before); the generic rules by default
  void set_mode_rules(ModeRulesKind& rules) { mode_rules_ = &rules; }
  /// the mode rules
  const ModeRulesKind& mode_rules() const { return *mode_rules_; }
  /// Declares a program without a physics world (one_dim): the world's settings (render,
  /// camera, video, overlay, modes) are not bound, and the flags that need a world (--frames,
  /// --video, --overlay, --replay, --size, --fps, --replay-fps, --record-interval,
  /// --checkpoint-every, --resume) are bad input. Call it before bind_shared().
  void set_worldless() { worldless_ = true; }
  /// Parses the command line, applies --set, validates every parameter, handles --params and
  /// --help, creates the output folder, then calls `body`. Returns the exit code: 0, 2 for bad
  /// input (one line "error: ..." on stderr, nothing written), 3 diverged, 4 other failures,
  /// 130 interrupted.
  int main(int argc, char** argv, const std::function<int(Run&)>& body);
  /// The same as main(), for callers in the same process (the Python module): bad input throws
  /// InputError, whose what() is the line main() prints after "error: ", and any other failure
  /// before the run its exception, instead of printing them; --help and --params print as
  /// main() does. Returns the exit code: 0, or the run's 3, 4 or 130 (outputs written).
  int execute(int argc, char** argv, const std::function<int(Run&)>& body);
  /// Binds the render, camera, video, overlay, metrics and modes configs to params() (once; later
  /// calls do nothing). main() and execute() call it; they are bound after the program's own
  /// configs so that a program can change their defaults first. A caller that builds an experiment
  /// from params() without main() calls it after binding its configs.
  void bind_shared();

 private:
  std::string name_, description_, default_simtime_;
  ParamTable params_;
  render::RenderConfig render_;
  render::CameraConfig camera_;
  render::VideoConfig video_;
  render::OverlayConfig overlay_;
  MetricsConfig metrics_;
  ModesConfig modes_;
  GenericModes generic_modes_;
  ModeRulesKind* mode_rules_ = &generic_modes_;
  bool render_bound_ = false;
  bool worldless_ = false;
};

}  // namespace playful::sim

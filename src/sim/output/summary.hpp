// summary.hpp (internal): summary.json, built in one place for every way a run ends: finished,
// diverged, interrupted, failed, and for programs without a physics world.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "playful/base/files.hpp"
#include "playful/params.hpp"
#include "playful/physics/arena.hpp"
#include "playful/physics/robot.hpp"
#include "playful/sim/analysis/metrics.hpp"
#include "playful/sim/output/run_options.hpp"

namespace playful::sim {

/// How a run ended.
struct Outcome {
  std::string status = "ok";  ///< ok, diverged, interrupted or failed
  int code = exit_code::ok;   ///< the program's exit code
  std::string message;        ///< what went wrong (empty when ok)
  /// records a failure that happened while closing outputs; an earlier failure keeps its status
  /// (a message already recorded is not repeated)
  void add_failure(const std::string& what);
};

/// Builds summary.json: the run's identity, its outcome, times, body and arena, options,
/// parameters and metrics. Keys are sorted, numbers in shortest round-trip form.
class Summary {
 public:
  /// the identity of the run: program, options and every parameter's value
  Summary(const std::string& program, const RunOptions& options, const ParamTable& params);
  ~Summary();
  Summary(const Summary&) = delete;
  Summary& operator=(const Summary&) = delete;
  /// the outcome
  void outcome(const Outcome& outcome);
  /// the simulated time reached and asked for, s; the wall time of the whole run (from the
  /// start of the program to its outputs, what the user waited for) and of the loop alone, s;
  /// and the steps taken
  void times(double simulated_s, double requested_s, double wall_s, double loop_wall_s,
             std::uint64_t control_steps, std::uint64_t physics_steps);
  /// the robot's name, sensors, motors, mass and degrees of freedom
  void robot(const physics::Robot& robot);
  /// the arena's name, or "none", and its walls ("arena_rings", from the inside out)
  void arena(const physics::Arena* arena);
  /// the plots: "ok", "off" (--no-plots) or "failed: <why>"
  void plots(const std::string& state);
  /// a resumed run: the checkpoint and the time it continued from, s
  void resumed(const std::string& checkpoint, double from_s);
  /// the sink the metrics report into
  MetricsSink& metrics();
  /// writes `folder`/summary.json atomically
  void write(const std::filesystem::path& folder) const;
  /// writes the summary into `file` (summary.json's part file, opened and reserved when the run
  /// began, so that a full disk still takes it) and commits it
  void write(base::AtomicFile& file) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace playful::sim

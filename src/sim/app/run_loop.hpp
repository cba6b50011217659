// run_loop.hpp (internal): the loop of a run: control steps to the end time, the checkpoint
// schedule, stopping on SIGINT/SIGTERM, the progress line, and how the loop ended.
#pragma once

#include <csignal>
#include <functional>
#include <optional>
#include <string>

#include "playful/sim/core/experiment.hpp"
#include "sim/output/summary.hpp"

namespace playful::sim {

/// Catches SIGINT and SIGTERM while it lives and restores the old handlers after (a program
/// embedding the library, Python's for one, gets its own back). It spans the whole run, the
/// outputs included: a second signal while the summary is written (a batch system signals every
/// process of a job, and the sweep runner forwards the same signal) must not kill the program
/// before its summary is on disk.
class StopSignals {
 public:
  /// installs the handlers and clears any earlier signal
  StopSignals();
  /// restores the handlers that were there before
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  /// the first signal caught since construction (SIGINT or SIGTERM), 0 when none
  static int received();

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

/// Checkpoints at whole multiples of an interval of simulated time, counted so that no rounding
/// accumulates.
class CheckpointSchedule {
 public:
  /// every `interval` s (none: never), the first after `now`
  CheckpointSchedule(std::optional<double> interval, double now);
  /// true when a checkpoint is due at simulated time `t`; then the next one is scheduled
  bool due(double t);
  /// true when checkpoints are written at all
  bool active() const { return interval_ > 0; }

 private:
  double interval_ = 0;
  double index_ = 0;
};

/// Runs an experiment to its end time.
class RunLoop {
 public:
  /// `end_s`: simulated time to reach; `write_checkpoint` is called when one is due and when a
  /// signal stops a checkpointing run; `progress` prints a progress line on stderr
  RunLoop(Experiment& experiment, std::string program, double end_s, CheckpointSchedule checkpoints,
          std::function<void()> write_checkpoint, bool progress);
  /// steps until the end time, a stop signal (caught by a StopSignals that the caller holds) or a
  /// failure; returns how it ended. Numerical
  /// trouble (NumericalError) is "diverged" (exit 3), any other error "failed" (exit 4).
  Outcome run();
  /// wall-clock seconds the loop took
  double wall_s() const { return wall_s_; }

 private:
  void print_progress(double wall_s) const;
  Experiment& e_;
  std::string program_;
  double end_s_;
  CheckpointSchedule checkpoints_;
  std::function<void()> write_checkpoint_;
  bool progress_;
  double wall_s_ = 0;
};

/// A duration as a short readable text: "42.0s", "12.5m", "2.00h".
std::string format_seconds(double s);

}  // namespace playful::sim

// hook.hpp: a mechanism that the experiment runs at named points of every control step (the
// reward, the teaching by a coupling or a teacher, the behaviour memory). A hook owns its
// parameters and its state, saves its own section of checkpoint.json and may add columns to
// series.csv, metrics to summary.json and files of its own; the experiment only calls it.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "playful/control/capabilities.hpp"
#include "playful/sim/core/observer.hpp"

namespace playful::sim {

class Experiment;

/// A hook's saved state, its section of checkpoint.json: named arrays of numbers and named
/// texts (doubles saved exactly).
struct HookState {
  std::vector<std::pair<std::string, std::vector<double>>> numbers;  ///< e.g. {"mean", {0.3}}
  std::vector<std::pair<std::string, std::string>> texts;            ///< e.g. {"rng", "..."}
  /// the numbers named `name`; throws InputError naming `hook` and `name` when there are none
  const std::vector<double>& get_numbers(const std::string& name, std::string_view hook) const;
  /// the one number named `name` (an array of one); throws InputError otherwise
  double get_number(const std::string& name, std::string_view hook) const;
  /// the text named `name`; throws InputError naming `hook` and `name` when there is none
  const std::string& get_text(const std::string& name, std::string_view hook) const;
};

/// Gives the mode label of the window that holds a simulated time, s ("" when none does).
using LabelAt = std::function<std::string(double)>;

/// A mechanism run at named points of each control step. Every method but name() has a default
/// that does nothing. A hook type that others look up (Experiment::find) has a `static constexpr
/// std::string_view kName` equal to its name().
class Hook {
 public:
  virtual ~Hook() = default;
  /// its name: its section of checkpoint.json and the start of its messages, e.g. "reward"
  virtual std::string_view name() const = 0;
  /// called when it is added to `experiment`: finds what it needs there once (controller
  /// capabilities, other hooks); throws InputError when the experiment lacks it
  virtual void attach(Experiment& experiment) { (void)experiment; }
  /// called after the experiment's controller was replaced (Experiment::set_controller); attaches
  /// again by default
  virtual void controller_changed(Experiment& experiment) { attach(experiment); }
  /// called when it is removed (Experiment::remove_hook): undoes what it did to the controller
  virtual void detach(Experiment& experiment) { (void)experiment; }
  /// every control step, after sense and noise, before the controller's step
  virtual void before_control(Experiment& experiment) { (void)experiment; }
  /// every control step, after the physics steps, before the observers
  virtual void after_physics(Experiment& experiment) { (void)experiment; }
  /// the names of its columns in series.csv, after the controller's inspectables
  virtual std::span<const std::string> series_names() const { return {}; }
  /// their current values (series_names().size() of them); must not allocate
  virtual void series_values(std::span<double> out) const { (void)out; }
  /// its metrics for summary.json
  virtual void report(MetricsSink& sink) const { (void)sink; }
  /// writes its own files at the end of a run into `folder`; `label_at` gives the modes'
  /// labels (empty when the run has no modes observer)
  virtual void write_files(const std::filesystem::path& folder, const LabelAt& label_at) const {
    (void)folder;
    (void)label_at;
  }
  /// its state for checkpoints
  virtual HookState state() const { return {}; }
  /// continues from a saved state(); throws InputError when it does not fit
  virtual void restore(const HookState& state) { (void)state; }
};

/// A hook that teaches the brain: before each control step but the first it gives the brain's
/// Teachable capability a motor target and a gain (docs/guided.md). Subclasses compute the
/// target in teach_now(); this base checks the gain and hands both to the brain. A hook that
/// overrides replaces, whatever its gain, the teaching of the hooks before it.
class TeachingHook : public Hook {
 public:
  /// `overrides`: hand the brain this hook's target even at gain 0 (no teaching this step)
  explicit TeachingHook(bool overrides = false) : overrides_(overrides) {}
  void attach(Experiment& experiment) override;
  /// a controller swapped in that cannot be taught (a Python one) is simply not taught
  void controller_changed(Experiment& experiment) override;
  void before_control(Experiment& experiment) final;
  /// the motor target given before the last step (valid while gain() > 0)
  std::span<const double> target() const { return target_; }
  /// the teaching gain given before the last step (0: none)
  double gain() const { return gain_; }

 protected:
  /// writes this step's motor target into `target` (m values) and returns its gain (0: no
  /// teaching this step); called before every control step but the first
  virtual double teach_now(const Experiment& experiment, std::span<double> target) = 0;
  /// what the brain must be for this hook, for the message when it cannot be taught (e.g.
  /// "guide.coupling: the teaching needs")
  virtual std::string needs() const = 0;

 private:
  bool overrides_;
  control::Teachable* brain_ = nullptr;
  std::vector<double> target_;
  double gain_ = 0;
};

}  // namespace playful::sim

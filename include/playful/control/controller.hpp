// controller.hpp: the interface every controller implements, and two trivial ones (sine and
// constant) for tests and comparisons. Knows nothing of physics.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "playful/params.hpp"

namespace playful::control {

/// A controller maps n sensor values to m motor values in [-1, 1], once per control step.
class Controller {
 public:
  /// a controller for n sensors and m motors (both > 0)
  Controller(std::size_t n, std::size_t m);
  virtual ~Controller() = default;
  /// n
  std::size_t sensor_count() const { return n_; }
  /// m
  std::size_t motor_count() const { return m_; }
  /// one control step with learning: reads x (n values), writes y (m values).
  /// Throws std::invalid_argument on wrong sizes, InputError-free; a non-finite x throws
  /// playful::NumericalError naming the channel.
  virtual void step(std::span<const double> x, std::span<double> y) = 0;
  /// the same step with every learned quantity held fixed
  virtual void step_no_learning(std::span<const double> x, std::span<double> y) = 0;
  /// names of the values worth recording (e.g. "E", "C[0][0]"); fixed after construction
  virtual const std::vector<std::string>& inspectable_names() const;
  /// writes the current inspectable values, in the order of inspectable_names()
  virtual void inspectables(std::span<double> out) const;
  /// the current value of one inspectable (index into inspectable_names(); throws
  /// std::out_of_range past the end). The default reads them all into a buffer sized on first
  /// use; a controller with a costly inspectable overrides it to compute only what is asked.
  virtual double inspectable(std::size_t index) const;
  /// the number of eigenvalues of the sensorimotor loop's matrix L with modulus above 1 (the
  /// directions the loop amplifies), for a controller that has such a matrix; none otherwise
  virtual std::optional<int> unstable_modes() const { return std::nullopt; }
  /// scales the controller's coming learning steps by `factor` (1: plain learning), as the
  /// behaviour-based reinforcement asks (sim::RewardConfig); a controller whose learning cannot
  /// be scaled so ignores it
  virtual void set_learning_factor(double factor) { (void)factor; }
  /// a teaching signal for the coming learning step only: pulls the motor output of the last
  /// step towards `target` (m values, each clipped to [-0.95, 0.95]) with strength `gain` (0:
  /// none), added to the controller's own learning (guided self-organisation); a controller
  /// that cannot be taught ignores it. Throws std::invalid_argument on a wrong size.
  virtual void set_motor_teaching(std::span<const double> target, double gain);
  /// distal teaching for the coming learning step: a sensor target (n values) that the
  /// controller turns into a motor target through its self-model, then as set_motor_teaching;
  /// a controller without a self-model ignores it. Throws std::invalid_argument on a wrong size.
  virtual void set_sensor_teaching(std::span<const double> target, double gain);
  /// everything the controller has learned or counted, as JSON text (doubles round-trip
  /// exactly), for checkpoints; "{}" for a controller without state
  virtual std::string state_json() const;
  /// continues from text written by state_json() of a controller of the same kind and sizes;
  /// throws InputError on malformed text or wrong shapes
  virtual void restore_state_json(const std::string& text);

 protected:
  /// throws std::invalid_argument unless x has n and y has m entries
  void check_sizes(std::span<const double> x, std::span<double> y) const;

 private:
  std::size_t n_;
  std::size_t m_;
  mutable std::vector<double> inspect_buffer_;  // for the default inspectable()
};

/// Parameters of the sine controller.
struct SineConfig {
  double amplitude = 0.8;    ///< motor amplitude
  double period = 100;       ///< period, control steps
  double phase_shift = 0.5;  ///< phase between neighbouring motors, rad
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "sine") const;
  /// binds every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "sine");
};

/// y_i = amplitude sin(2 pi t / period + i phase_shift), ignoring the sensors.
class SineController : public Controller {
 public:
  /// n sensors, m motors
  SineController(std::size_t n, std::size_t m, const SineConfig& config = {});
  void step(std::span<const double> x, std::span<double> y) override;
  void step_no_learning(std::span<const double> x, std::span<double> y) override;
  /// {"kind": "sine", "t": steps taken}
  std::string state_json() const override;
  /// restores the step count
  void restore_state_json(const std::string& text) override;

 private:
  SineConfig cfg_;
  std::uint64_t t_ = 0;
};

/// y_i = a fixed value (0 by default): the body just holds its servos.
class ConstantController : public Controller {
 public:
  /// n sensors, m motors, every motor at `value`
  ConstantController(std::size_t n, std::size_t m, double value = 0.0);
  void step(std::span<const double> x, std::span<double> y) override;
  void step_no_learning(std::span<const double> x, std::span<double> y) override;

 private:
  double value_;
};

}  // namespace playful::control

// controller.hpp: the interface every controller implements (a step with and without learning),
// and two trivial ones (sine and constant) for tests and comparisons. What a controller can do
// beyond that it says by inheriting the interfaces of capabilities.hpp. Knows nothing of physics.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "playful/control/capabilities.hpp"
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

 protected:
  /// throws std::invalid_argument unless x has n and y has m entries
  void check_sizes(std::span<const double> x, std::span<double> y) const;

 private:
  std::size_t n_;
  std::size_t m_;
};

/// Parameters of the sine controller.
struct SineConfig {
  double amplitude = 0.8;    ///< motor amplitude
  double period = 100;       ///< period, control steps
  double phase_shift = 0.5;  ///< phase between neighbouring motors, rad
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "brain.sine") const;
  /// binds every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "brain.sine");
};

/// y_i = amplitude sin(2 pi t / period + i phase_shift), ignoring the sensors.
class SineController : public Controller, public Savable {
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

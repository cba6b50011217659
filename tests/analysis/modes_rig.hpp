// modes_rig.hpp (tests): what the tests of the mode rules share: a controller of fixed motor
// values, a sink that keeps what the observer reports, and a run of a body with the modes
// observer and the rules of its kind.
#pragma once

#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "playful/control/controller.hpp"
#include "playful/math.hpp"
#include "playful/physics/arena.hpp"
#include "playful/physics/robot.hpp"
#include "playful/sim/analysis/modes.hpp"
#include "playful/sim/core/experiment.hpp"

namespace playful::test {

using Labels = std::vector<std::string>;

// a controller that writes fixed motor values
class Fixed : public control::Controller {
 public:
  Fixed(std::size_t n, std::vector<double> y) : Controller(n, y.size()), y_(std::move(y)) {}
  void step(std::span<const double>, std::span<double> y) override {
    std::copy(y_.begin(), y_.end(), y.begin());
  }
  void step_no_learning(std::span<const double> x, std::span<double> y) override { step(x, y); }

 private:
  std::vector<double> y_;
};

// what report() writes, by name
struct Report : sim::MetricsSink {
  void number(const std::string& name, std::optional<double> v) override { values[name] = v; }
  void numbers(const std::string&, std::span<const std::optional<double>>) override {}
  std::map<std::string, std::optional<double>> values;
};

// runs an experiment for `seconds` with the modes observer, `act` called before every step with
// the time; returns the observer's labels, `report` its metrics
inline Labels run_modes(physics::World& world, physics::Robot& robot, control::Controller& brain,
                        const physics::Arena* arena, const sim::ModeRulesKind& rules,
                        double seconds, const std::function<void(double)>& act = {},
                        Report* report = nullptr, int control_interval = 1) {
  sim::ExperimentConfig ec;
  ec.control_interval = control_interval;
  sim::Experiment e(world, robot, brain, arena, ec, 1);
  sim::ModesObserver modes(e, sim::ModesConfig{}, seconds, rules);
  e.add_observer(modes);
  while (e.time() < seconds - 1e-9) {
    if (act) act(e.time());
    e.step();
  }
  if (report) modes.report(*report);
  return modes.labels();
}

// true at the first step at or after `at` seconds, once
struct Once {
  double at;
  bool done = false;
  bool operator()(double t) {
    if (done || t < at - 1e-9) return false;
    done = true;
    return true;
  }
};

// how many windows have `label`
inline int count(const Labels& labels, const std::string& label) {
  return static_cast<int>(std::count(labels.begin(), labels.end(), label));
}

// sets every part of a robot moving
inline void throw_parts(physics::Robot& robot, const Vec3& v) {
  for (const auto* b : robot.parts()) const_cast<physics::Body*>(b)->set_velocity(v, {0, 0, 0});
}

}  // namespace playful::test

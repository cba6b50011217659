#include "playful/sim/core/experiment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "playful/errors.hpp"

namespace playful::sim {

void ExperimentConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void ExperimentConfig::bind(ParamTable& t, const std::string& p) {
  t.integer(p + ".control_interval", control_interval, {1, 100}, "physics steps",
            "physics steps per control step");
  t.real(p + ".hold_time", hold_time, {0, 1e6}, "s",
         "the robot's main body is held fixed this long at the start");
  t.flag(p + ".learning", learning, "false: the controller acts with its learned state frozen");
  noise.bind(t, "noise");
}

namespace {
// the controller must fit the robot
void check_controller_sizes(const control::Controller& c, const physics::Robot& robot) {
  if (c.sensor_count() != robot.sensor_count() || c.motor_count() != robot.motor_count())
    throw std::invalid_argument(
        "experiment: the controller has " + std::to_string(c.sensor_count()) + " sensors and " +
        std::to_string(c.motor_count()) + " motors, the robot " +
        std::to_string(robot.sensor_count()) + " and " + std::to_string(robot.motor_count()));
}
}  // namespace

Experiment::Experiment(physics::World& world, physics::Robot& robot,
                       control::Controller& controller, const physics::Arena* arena,
                       const ExperimentConfig& config, std::uint64_t seed)
    : world_(world),
      robot_(robot),
      controller_(&controller),
      arena_(arena),
      cfg_(config),
      noise_(robot.sensor_count(), config.noise, seed ^ 0x9e3779b97f4a7c15ull),
      x_(robot.sensor_count(), 0.0),
      x_noisy_(robot.sensor_count(), 0.0),
      y_(robot.motor_count(), 0.0) {
  cfg_.validate();
  check_controller_sizes(controller, robot);
  find_capabilities();
  // a body built through a wall or through itself is an error (a warning when allowed)
  for (const auto& o : world_.check_start_overlaps())
    std::fprintf(stderr, "warning: the start: %s and %s interpenetrate %.3f m\n", o.first.c_str(),
                 o.second.c_str(), o.depth);
  // hold the robot at the start if asked
  if (cfg_.hold_time > 0) {
    robot_.hold(true);
    holding_ = true;
  }
}

Experiment::~Experiment() = default;

void Experiment::find_capabilities() {
  // looked up once here, never in the step
  inspectable_ = control::capability<const control::Inspectable>(*controller_);
  inspect_.assign(inspectable_names().size(), 0.0);
  inspect_fresh_ = false;
}

Hook& Experiment::add_hook(std::unique_ptr<Hook> hook) {
  if (!hook) throw std::invalid_argument("experiment: add_hook(null)");
  if (this->hook(hook->name()))
    throw InputError(std::string(hook->name()) + ": the experiment has this hook already");
  // the hook sees itself among the hooks while it attaches; it is taken back if it throws
  hooks_.push_back(std::move(hook));
  try {
    hooks_.back()->attach(*this);
  } catch (...) {
    hooks_.pop_back();
    throw;
  }
  return *hooks_.back();
}

bool Experiment::remove_hook(std::string_view name) {
  const auto it = std::find_if(hooks_.begin(), hooks_.end(),
                               [name](const auto& h) { return h->name() == name; });
  if (it == hooks_.end()) return false;
  (*it)->detach(*this);
  hooks_.erase(it);
  return true;
}

Hook* Experiment::hook(std::string_view name) const {
  for (const auto& h : hooks_)
    if (h->name() == name) return h.get();
  return nullptr;
}

void Experiment::step() {
  // release the robot once the hold time is over
  if (holding_ && world_.time() >= cfg_.hold_time) {
    robot_.hold(false);
    holding_ = false;
  }
  // sense and add noise
  robot_.sense(x_);
  x_noisy_ = x_;
  noise_.add(x_noisy_);
  // the hooks before control (the teachers), from the state the last step reached
  for (const auto& h : hooks_) h->before_control(*this);
  // control
  if (cfg_.learning)
    controller_->step(x_noisy_, y_);
  else
    controller_->step_no_learning(x_noisy_, y_);
  inspect_fresh_ = false;
  // act and step the physics
  robot_.act(y_);
  for (int i = 0; i < cfg_.control_interval; ++i) world_.step();
  ++steps_;
  // the hooks after physics (the reward of the state reached, the memory)
  for (const auto& h : hooks_) h->after_physics(*this);
  // let the observers look
  for (auto* o : observers_) o->observe(*this);
}

void Experiment::set_controller(control::Controller& controller) {
  check_controller_sizes(controller, robot_);
  control::Controller* before = controller_;
  controller_ = &controller;
  find_capabilities();
  // every hook finds its capabilities in the new brain; one that cannot work with it undoes all
  try {
    for (const auto& h : hooks_) h->controller_changed(*this);
  } catch (...) {
    controller_ = before;
    find_capabilities();
    for (const auto& h : hooks_) h->controller_changed(*this);
    throw;
  }
}

ExperimentState Experiment::state() const {
  return {steps_, holding_, noise_.rng_state(), noise_.means(), x_, x_noisy_, y_};
}

void Experiment::restore(const ExperimentState& s) {
  auto check = [](const std::vector<double>& v, std::size_t size, const std::string& what) {
    if (v.size() != size)
      throw InputError("experiment state: " + what + " has " + std::to_string(v.size()) +
                       " values, expected " + std::to_string(size));
    for (double d : v)
      if (!std::isfinite(d))
        throw InputError("experiment state: " + what + " has a value that is not finite");
  };
  check(s.x, x_.size(), "x");
  check(s.x_noisy, x_noisy_.size(), "x_noisy");
  check(s.y, y_.size(), "y");
  if (s.holding && !holding_)
    throw InputError("experiment state: the body is held, but this run holds it not");
  noise_.restore(s.noise_rng, s.noise_means);
  // release the hold as the saved run had
  if (holding_ && !s.holding) {
    robot_.hold(false);
    holding_ = false;
  }
  steps_ = s.control_steps;
  x_ = s.x;
  x_noisy_ = s.x_noisy;
  y_ = s.y;
  // the controller was restored before: read its inspectables again when asked
  inspect_fresh_ = false;
}

const std::vector<std::string>& Experiment::inspectable_names() const {
  static const std::vector<std::string> none;
  return inspectable_ ? inspectable_->inspectable_names() : none;
}

std::span<const double> Experiment::inspectables() const {
  if (!inspect_fresh_) {
    if (inspectable_) inspectable_->inspectables(inspect_);
    inspect_fresh_ = true;
  }
  return inspect_;
}

double Experiment::inspectable(std::size_t index) const {
  if (inspect_fresh_ && index < inspect_.size()) return inspect_[index];
  if (!inspectable_) throw std::out_of_range("experiment: the controller has no inspectables");
  return inspectable_->inspectable(index);
}

control::BrainMatrices Experiment::brain_matrices() const {
  return inspectable_ ? inspectable_->matrices() : control::BrainMatrices{};
}

}  // namespace playful::sim

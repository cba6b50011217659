#include "playful/control/controller.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>

namespace playful::control {

Controller::Controller(std::size_t n, std::size_t m) : n_(n), m_(m) {
  if (n == 0 || m == 0)
    throw std::invalid_argument("controller needs at least one sensor and one motor");
}

void Controller::check_sizes(std::span<const double> x, std::span<double> y) const {
  if (x.size() != n_)
    throw std::invalid_argument("controller: " + std::to_string(x.size()) +
                                " sensor values, expected " + std::to_string(n_));
  if (y.size() != m_)
    throw std::invalid_argument("controller: " + std::to_string(y.size()) +
                                " motor values, expected " + std::to_string(m_));
}

void SineConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void SineConfig::bind(ParamTable& t, const std::string& p) {
  t.real(p + ".amplitude", amplitude, {0, 1}, "-", "motor amplitude");
  t.real(p + ".period", period, {2, 1e9}, "control steps", "period of the sine");
  t.real(p + ".phase_shift", phase_shift, {-std::numbers::pi, std::numbers::pi}, "rad",
         "phase between neighbouring motors");
}

SineController::SineController(std::size_t n, std::size_t m, const SineConfig& config)
    : Controller(n, m), cfg_(config) {
  cfg_.validate();
}

void SineController::step(std::span<const double> x, std::span<double> y) {
  step_no_learning(x, y);
}

void SineController::step_no_learning(std::span<const double> x, std::span<double> y) {
  check_sizes(x, y);
  // a travelling wave over the motors
  const double phase = 2 * std::numbers::pi * static_cast<double>(t_) / cfg_.period;
  for (std::size_t i = 0; i < y.size(); ++i)
    y[i] = cfg_.amplitude * std::sin(phase + static_cast<double>(i) * cfg_.phase_shift);
  ++t_;
}

std::string SineController::state_json() const {
  return nlohmann::json{{"kind", "sine"}, {"t", t_}}.dump();
}

void SineController::restore_state_json(const std::string& text) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object() || j.size() != 2 || j.value("kind", nlohmann::json()) != "sine" ||
      !j.contains("t") || !j["t"].is_number_unsigned())
    throw InputError("sine controller state: expected {\"kind\": \"sine\", \"t\": steps}");
  t_ = j["t"].get<std::uint64_t>();
}

ConstantController::ConstantController(std::size_t n, std::size_t m, double value)
    : Controller(n, m), value_(value) {
  if (!(value >= -1 && value <= 1))
    throw InputError("constant controller: value " + format_real(value) + " is not in [-1, 1]");
}

void ConstantController::step(std::span<const double> x, std::span<double> y) {
  step_no_learning(x, y);
}

void ConstantController::step_no_learning(std::span<const double> x, std::span<double> y) {
  check_sizes(x, y);
  for (auto& v : y) v = value_;
}

}  // namespace playful::control

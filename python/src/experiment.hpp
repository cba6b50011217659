// experiment.hpp: playful.Experiment's C++ side: a bundled program's parts, built as the program
// builds them, to step, look into, render, save and restore from Python.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "playful/base/files.hpp"
#include "playful/control/dep.hpp"
#include "playful/control/homeokinesis.hpp"
#include "playful/errors.hpp"
#include "playful/render/renderer.hpp"
#include "playful/robots/programs.hpp"
#include "playful/sim/app/setup.hpp"
#include "playful/sim/core/guide.hpp"
#include "playful/sim/core/memory.hpp"
#include "playful/sim/core/reward.hpp"
#include "playful/sim/output/checkpoint.hpp"
#include "playful/sim/output/recorder.hpp"
#include "support.hpp"

namespace playful::python {

/// A bundled program's experiment, built as the program builds it (sim::ProgramSetup).
class PyExperiment {
 public:
  PyExperiment(const std::string& name, std::uint64_t seed,
               const std::vector<std::pair<std::string, std::string>>& sets)
      : info_(sim::bundled_program(name)),
        program_(info_.name, info_.description, info_.default_simtime),
        setup_(info_.make()),
        seed_(seed) {
    if (!setup_->has_world())
      throw InputError(name + " has no physics world to step: run it whole with playful.run('" +
                       name + "')");
    // the program's parameters, then the settings as --set applies them, then every check
    setup_->bind(program_);
    program_.bind_shared();
    for (const auto& [key, value] : sets) program_.params().set(key, value);
    program_.params().validate();
    {
      py::gil_scoped_release release;
      const std::lock_guard lock(ode_lock());
      parts_ = setup_->build(seed);
    }
    brain_ = parts_.controller.get();
    columns_ = sim::series_columns(e());
    row_.assign(columns_.size(), 0.0);
  }

  ~PyExperiment() {
    // the parts go with the lock held; the Python controller takes the GIL back to go
    py::gil_scoped_release release;
    const std::lock_guard lock(ode_lock());
    { const sim::Assembly gone = std::move(parts_); }  // its members in reverse order
    python_.reset();
  }
  PyExperiment(const PyExperiment&) = delete;
  PyExperiment& operator=(const PyExperiment&) = delete;

  sim::Experiment& e() const { return *parts_.experiment; }

  // n control steps without the GIL; a pending signal (Ctrl-C) is looked at every 1024 steps
  void step(long long n) {
    if (n < 0) throw py::value_error("step: n is negative (" + std::to_string(n) + ")");
    BusyGuard guard(busy_);
    if (diverged_) {
      set_diverged(*diverged_);
      throw py::error_already_set();
    }
    std::optional<StepDiverged> fault;
    {
      py::gil_scoped_release release;
      const std::lock_guard lock(ode_lock());
      try {
        for (long long i = 0; i < n; ++i) {
          e().step();
          if ((i & 1023) == 1023) {
            py::gil_scoped_acquire gil;
            if (PyErr_CheckSignals() != 0) throw py::error_already_set();
          }
        }
      } catch (const physics::DivergenceError& d) {
        // the world's message names the body and the time
        fault = StepDiverged{d.what(), d.time(),
                             d.body().empty() ? std::nullopt : std::optional(d.body())};
      } catch (const NumericalError& d) {
        fault = StepDiverged{"t = " + format_real(e().time()) + " s: " + d.what(), e().time(),
                             std::nullopt};
      }
    }
    if (fault) {
      diverged_ = fault;
      set_diverged(*fault);
      throw py::error_already_set();
    }
  }

  // n steps, a series.csv row after every `every` of them: the rows as an array (rows, columns)
  py::array_t<double> record(long long n, long long every) {
    if (every < 1) throw py::value_error("record: every must be at least 1");
    if (n < 0) throw py::value_error("record: n is negative (" + std::to_string(n) + ")");
    const auto rows = static_cast<py::ssize_t>(n / every);
    py::array_t<double> out({rows, static_cast<py::ssize_t>(columns_.size())});
    double* data = out.mutable_data();
    for (py::ssize_t r = 0; r < rows; ++r) {
      step(every);
      sim::series_row(e(), std::span<double>(data + r * static_cast<py::ssize_t>(columns_.size()),
                                             columns_.size()));
    }
    return out;
  }

  // the names of the series.csv columns, in order
  const std::vector<std::string>& columns() const { return columns_; }

  // the series.csv row as a dict
  py::dict inspectables() const {
    sim::series_row(e(), row_);
    py::dict d;
    for (std::size_t i = 0; i < columns_.size(); ++i) d[py::str(columns_[i])] = row_[i];
    return d;
  }

  // a frame as the programs' --frames draw it, (height, width, 3) uint8
  py::array_t<std::uint8_t> render(int width, int height) {
    BusyGuard guard(busy_);
    if (!renderer_ || renderer_->config().width != width || renderer_->config().height != height) {
      render::RenderConfig config = program_.render();
      config.width = width;
      config.height = height;
      renderer_.reset();
      renderer_ = std::make_unique<render::Renderer>(config, program_.camera());
    }
    const render::Image* image = nullptr;
    {
      py::gil_scoped_release release;
      const std::lock_guard lock(ode_lock());  // one GL context drawing at a time, too
      scene_.clear();
      e().world().export_scene(scene_);
      scene_.focus = e().robot().main_body().position();
      image = &renderer_->render(scene_, e().time());
    }
    py::array_t<std::uint8_t> out({image->height, image->width, 3});
    std::copy(image->rgb.begin(), image->rgb.end(), out.mutable_data());
    return out;
  }

  // the whole state as checkpoint.json, which --resume continues; the brain's state even while
  // a Python controller drives
  void save(const std::string& path) const {
    BusyGuard guard(busy_);
    auto c = sim::capture_checkpoint(e(), info_.name, seed_, program_.params(),
                                     e().time() + sim::RunOptions{}.record_interval, true);
    const auto* savable = control::capability<const control::Savable>(*brain_);
    c.controller = savable ? savable->state_json() : "{}";
    base::write_file_atomically(path, sim::checkpoint_json(c));
  }

  // continues from a checkpoint of the same program, seed and parameters (--resume's checks)
  void restore(const std::string& path) {
    BusyGuard guard(busy_);
    const auto c = sim::read_checkpoint(path);
    sim::check_checkpoint_run(c, info_.name, seed_, program_.params(), path);
    py::gil_scoped_release release;
    const std::lock_guard lock(ode_lock());
    // the brain takes the saved controller state; a Python controller keeps driving after
    control::Controller& active = e().controller();
    e().set_controller(*brain_);
    try {
      sim::restore_checkpoint(c, e(), path);
    } catch (...) {
      e().set_controller(active);
      throw;
    }
    e().set_controller(active);
    diverged_.reset();
  }

  // fn(x) -> y each step, or None for the brain again
  void set_controller(const py::object& fn) {
    BusyGuard guard(busy_);
    if (fn.is_none()) {
      e().set_controller(*brain_);
      python_.reset();
    } else {
      if (!PyCallable_Check(fn.ptr())) throw py::type_error("set_controller: not callable");
      auto c = std::make_unique<PythonController>(e().robot().sensor_count(),
                                                  e().robot().motor_count(), fn);
      e().set_controller(*c);
      python_ = std::move(c);
    }
    // the inspectables are the active controller's
    columns_ = sim::series_columns(e());
    row_.assign(columns_.size(), 0.0);
  }

  // fn(experiment) -> reward after each step, or None for the configured reward (reward.*)
  void set_reward(const py::object& fn) {
    BusyGuard guard(busy_);
    const sim::RewardConfig& config = parts_.mechanisms.reward;
    sim::RewardFunction reward;
    if (fn.is_none()) {
      reward = sim::make_reward(config);
    } else {
      if (!PyCallable_Check(fn.ptr())) throw py::type_error("set_reward: not callable");
      auto python = std::make_shared<PythonFunction>(fn);
      reward = [this, python](const sim::Experiment&) {
        py::gil_scoped_acquire gil;
        const double r = (*python)(self()).cast<double>();
        if (!std::isfinite(r)) throw NumericalError("reward: the Python reward is not finite");
        return r;
      };
    }
    // the reward hook takes the function, comes with it or goes without one
    auto* hook = e().find<sim::RewardHook>();
    if (reward && hook) {
      hook->set_function(std::move(reward));
    } else if (reward) {
      e().add_hook(std::make_unique<sim::RewardHook>(config, std::move(reward)));
    } else if (hook) {
      if (e().find<sim::MemoryHook>())
        throw InputError(
            "memory.enabled: the behaviour memory needs a reward; it cannot be removed");
      e().remove_hook(sim::RewardHook::kName);
    }
    // the reward's columns come and go with it
    columns_ = sim::series_columns(e());
    row_.assign(columns_.size(), 0.0);
  }

  // fn(experiment) -> a motor target (m numbers) or None before each step, taught at `gain`;
  // None for fn: the configured coupling (guide.*) again
  void set_teacher(const py::object& fn, double gain) {
    BusyGuard guard(busy_);
    if (fn.is_none()) {
      e().remove_hook(sim::TeacherHook::kName);
      return;
    }
    if (!PyCallable_Check(fn.ptr())) throw py::type_error("set_teacher: not callable");
    if (!std::isfinite(gain) || gain < 0)
      throw py::value_error("set_teacher: gain " + format_real(gain) + " is not a number >= 0");
    auto teacher = std::make_shared<PythonFunction>(fn);
    // the teacher runs after the other hooks and replaces their teaching
    e().remove_hook(sim::TeacherHook::kName);
    e().add_hook(std::make_unique<sim::TeacherHook>(
        [this, teacher, gain](const sim::Experiment&, std::span<double> target) {
          py::gil_scoped_acquire gil;
          const py::object result = (*teacher)(self());
          if (result.is_none()) return 0.0;
          motor_values(result, target, "teacher");
          return gain;
        }));
  }

  // the hook whose teaching the brain got before the last step: the teacher's, the coupling's
  // or the memory's; null without one
  const sim::TeachingHook* teaching() const {
    if (const auto* t = e().find<sim::TeacherHook>()) return t;
    if (const auto* c = e().find<sim::CouplingHook>()) return c;
    return e().find<sim::MemoryHook>();
  }

  // the existing Python object of this experiment, not a new one (GIL held by the caller)
  py::object self() { return py::cast(this, py::return_value_policy::reference); }

  bool python_controller() const { return python_ != nullptr; }
  const sim::ProgramInfo& info() const { return info_; }
  std::uint64_t seed() const { return seed_; }
  const ParamTable& params() const { return program_.params(); }
  control::Controller& brain() const { return *brain_; }
  const sim::Program& program() const { return program_; }

 private:
  const sim::ProgramInfo& info_;
  sim::Program program_;
  std::unique_ptr<sim::ProgramSetup> setup_;
  std::uint64_t seed_;
  sim::Assembly parts_;
  control::Controller* brain_ = nullptr;      // the program's brain, owned by parts_
  std::unique_ptr<PythonController> python_;  // the Python controller while one drives
  std::vector<std::string> columns_;
  mutable std::vector<double> row_;
  std::unique_ptr<render::Renderer> renderer_;
  Scene scene_;
  std::optional<StepDiverged> diverged_;
  mutable std::atomic<bool> busy_{false};
};

}  // namespace playful::python

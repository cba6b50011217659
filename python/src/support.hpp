// support.hpp: what the module's parts share: the lock that serialises ODE, playful.Diverged,
// numpy conversions, and the Python functions a run calls back (a controller, a reward, a
// teacher) with the GIL taken.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>

#include "playful/control/controller.hpp"
#include "playful/math.hpp"

namespace playful::python {

namespace py = pybind11;

/// ODE keeps process-wide state (its random numbers, its threading implementation), so one
/// experiment at a time builds, steps, restores, renders or goes (and one program runs): the lock
/// is taken with the GIL released (a Python controller takes the GIL while it is held), and is
/// recursive (a controller may step another experiment)
std::recursive_mutex& ode_lock();

/// playful.Diverged, made at import: a RuntimeError with the simulated time and the body at fault
extern PyObject* g_diverged;

/// numerical trouble in a step, raised as playful.Diverged once the GIL is held again
struct StepDiverged {
  std::string message;              ///< the command line's message
  double time;                      ///< simulated time of the fault, s
  std::optional<std::string> body;  ///< the body at fault, if a body diverged
};

/// sets playful.Diverged(message) with .time and .body as the current Python error
void set_diverged(const StepDiverged& d);

/// a fresh float64 array holding `v`
py::array_t<double> to_array(std::span<const double> v);

/// a fresh float64 array (3,) holding `v`
py::array_t<double> to_array(const Vec3& v);

/// the m motor values a Python function returned, checked, into `out`: ValueError on another
/// count, NumericalError on a value that is not finite (`who` names the function's role)
void motor_values(const py::object& result, std::span<double> out, const std::string& who);

// A controller written in Python: fn(x) -> y each control step, with x a fresh float64 array of
// the n noisy sensor values and y anything numpy turns into m finite numbers, clipped to
// [-1, 1]. It takes the GIL for each call; learning on or off makes no difference to it.
class PythonController final : public control::Controller {
 public:
  PythonController(std::size_t n, std::size_t m, py::object fn)
      : Controller(n, m), fn_(std::move(fn)) {}
  ~PythonController() override {
    // the function is a Python object: let it go with the GIL held
    py::gil_scoped_acquire gil;
    fn_ = py::object();
  }
  PythonController(const PythonController&) = delete;
  PythonController& operator=(const PythonController&) = delete;
  void step(std::span<const double> x, std::span<double> y) override { call(x, y); }
  void step_no_learning(std::span<const double> x, std::span<double> y) override { call(x, y); }

 private:
  void call(std::span<const double> x, std::span<double> y) {
    py::gil_scoped_acquire gil;
    motor_values(fn_(to_array(x)), y, "controller");
    for (double& v : y) v = std::clamp(v, -1.0, 1.0);
  }
  py::object fn_;
};

// A reward or a teacher written in Python: fn(experiment), called each control step with the
// GIL taken; the function goes with the GIL held.
class PythonFunction {
 public:
  explicit PythonFunction(py::object fn) : fn_(std::move(fn)) {}
  ~PythonFunction() {
    py::gil_scoped_acquire gil;
    fn_ = py::object();
  }
  PythonFunction(const PythonFunction&) = delete;
  PythonFunction& operator=(const PythonFunction&) = delete;
  // the function's result for `owner`, the Python experiment it is given (GIL held by the caller)
  py::object operator()(const py::handle& owner) const { return fn_(owner); }

 private:
  py::object fn_;
};

// an experiment used by one thread at a time: a second caller gets RuntimeError, not a race
class BusyGuard {
 public:
  explicit BusyGuard(std::atomic<bool>& busy) : busy_(busy) {
    if (busy_.exchange(true))
      throw std::runtime_error(
          "experiment: already in use (by another thread, or by its own Python controller)");
  }
  ~BusyGuard() { busy_ = false; }
  BusyGuard(const BusyGuard&) = delete;
  BusyGuard& operator=(const BusyGuard&) = delete;

 private:
  std::atomic<bool>& busy_;
};

}  // namespace playful::python

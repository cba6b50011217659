// module.cpp: the _playful extension (pybind11), wrapped by the playful package
// (python/playful/__init__.py). A bundled program as an Experiment to step, look inside, render,
// save and restore; the program's whole run in this process; its parameter listing. Every
// experiment is built by the library's own set-up of the program (sim::bundled_program), so that
// a Python run and the program's run with the same seed and settings are bit-identical.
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
#include "playful/sim/core/guide.hpp"
#include "playful/sim/core/memory.hpp"
#include "playful/sim/core/reward.hpp"
#include "playful/sim/output/checkpoint.hpp"
#include "playful/sim/output/recorder.hpp"

namespace py = pybind11;
using namespace playful;

namespace {

// ODE keeps process-wide state (its random numbers, its threading implementation), so one
// experiment at a time builds, steps, restores, renders or goes (and one program runs): the lock
// is taken with the GIL released
// (a Python controller takes the GIL while it is held), and is recursive (a controller may step
// another experiment)
std::recursive_mutex& ode_lock() {
  static std::recursive_mutex lock;
  return lock;
}

// playful.Diverged, made at import: a RuntimeError with the simulated time and the body at fault
PyObject* g_diverged = nullptr;

// numerical trouble in a step, raised as playful.Diverged once the GIL is held again
struct StepDiverged {
  std::string message;              // the command line's message
  double time;                      // simulated time of the fault, s
  std::optional<std::string> body;  // the body at fault, if a body diverged
};

// sets playful.Diverged(message) with .time and .body as the current Python error
void set_diverged(const StepDiverged& d) {
  py::object exc = py::reinterpret_borrow<py::object>(g_diverged)(d.message);
  exc.attr("time") = d.time;
  exc.attr("body") = d.body ? py::object(py::str(*d.body)) : py::object(py::none());
  PyErr_SetObject(g_diverged, exc.ptr());
}

// a fresh float64 array holding `v`
py::array_t<double> to_array(std::span<const double> v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// a fresh float64 array (3,) holding `v`
py::array_t<double> to_array(const Vec3& v) { return to_array(std::span<const double>(v)); }

// the m motor values a Python function returned, checked, into `out`: ValueError on another
// count, NumericalError on a value that is not finite (`who` names the function's role)
void motor_values(const py::object& result, std::span<double> out, const std::string& who) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(result);
  if (!a) throw py::error_already_set();
  if (a.size() != static_cast<py::ssize_t>(out.size()))
    throw py::value_error(who + ": the function returned " + std::to_string(a.size()) +
                          " values, the robot has " + std::to_string(out.size()) + " motors");
  const double* v = a.data();
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!std::isfinite(v[i]))
      throw NumericalError(who + ": motor " + std::to_string(i) + " from the Python " + who +
                           " is not finite");
    out[i] = v[i];
  }
}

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

// A bundled program's experiment, built as the program builds it (sim::ProgramSetup).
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
        fault = StepDiverged{d.what(), d.time(), d.body()};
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

// the program's parameters as --params lists them, after `sets`
py::list param_listing(const ParamTable& table) {
  py::list out;
  for (const auto& p : table.params()) {
    py::dict d;
    d["name"] = p.name;
    d["value"] = p.get();
    d["type"] = p.type;
    d["default"] = p.default_value;
    d["range"] = p.range;
    d["unit"] = p.unit;
    d["description"] = p.description;
    out.append(d);
  }
  return out;
}

py::list params_of(const std::string& name,
                   const std::vector<std::pair<std::string, std::string>>& sets) {
  const auto& info = sim::bundled_program(name);
  sim::Program program(info.name, info.description, info.default_simtime);
  const auto setup = info.make();
  setup->bind(program);
  program.bind_shared();
  for (const auto& [key, value] : sets) program.params().set(key, value);
  program.params().validate();
  return param_listing(program.params());
}

// the program's whole main in this process, without the GIL; bad input raises ValueError
int run_program(const std::string& name, const std::vector<std::string>& args) {
  std::vector<std::string> words{name};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  py::gil_scoped_release release;
  const std::lock_guard lock(ode_lock());
  return sim::bundled_execute(name, static_cast<int>(words.size()), argv.data());
}

// the brain's learned matrices, copied; AttributeError for a brain without them
template <class Brain, class Get>
py::object matrix_of(const control::Controller& c, const char* name, Get get) {
  if (const auto* b = dynamic_cast<const Brain*>(&c)) return py::cast(get(*b));
  throw py::attribute_error(std::string("this brain has no ") + name);
}

std::string brain_kind(const control::Controller& c) {
  if (dynamic_cast<const control::Homeokinesis*>(&c)) return "homeokinesis";
  if (dynamic_cast<const control::Dep*>(&c)) return "dep";
  if (dynamic_cast<const control::SineController*>(&c)) return "sine";
  if (dynamic_cast<const control::ConstantController*>(&c)) return "constant";
  return "other";
}

// a view of an experiment's brain
struct BrainView {
  PyExperiment* owner;
};

}  // namespace

PYBIND11_MODULE(_playful, m) {
  m.doc() = "playful's C++ core: the bundled programs as experiments (wrapped by playful)";
  m.attr("__version__") = PLAYFUL_VERSION;

  g_diverged = PyErr_NewExceptionWithDoc(
      "playful.Diverged",
      "The numbers of a run went bad: a body exploded or a value is not finite. The message is "
      "the command line's; .time is the simulated time (s), .body the body at fault (or None).",
      PyExc_RuntimeError, nullptr);
  py::object diverged = py::reinterpret_borrow<py::object>(g_diverged);
  diverged.attr("time") = py::none();
  diverged.attr("body") = py::none();
  m.attr("Diverged") = diverged;

  // bad input is ValueError with the command line's message; numerical trouble Diverged
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const physics::DivergenceError& d) {
      set_diverged({d.what(), d.time(), d.body()});
    } catch (const NumericalError& d) {
      set_diverged({d.what(), std::nan(""), std::nullopt});
    }
  });

  m.def(
      "programs",
      [] {
        py::list out;
        for (const auto& p : sim::bundled_programs()) {
          py::dict d;
          d["name"] = p.name;
          d["description"] = p.description;
          d["default_simtime"] = p.default_simtime;
          d["has_world"] = p.make()->has_world();
          out.append(d);
        }
        return out;
      },
      "every bundled program: name, description, default_simtime, has_world");
  m.def("params", &params_of, py::arg("name"), py::arg("sets"),
        "the parameters of program `name` after `sets` [(key, text)], as --params lists them");
  m.def("run_program", &run_program, py::arg("name"), py::arg("args"),
        "runs program `name` with command-line `args` in this process; returns its exit code");

  py::class_<BrainView>(m, "Brain", "the brain of an Experiment (copies of its matrices)")
      .def_property_readonly(
          "kind", [](const BrainView& b) { return brain_kind(b.owner->brain()); },
          "homeokinesis, dep, sine or constant")
      .def_property_readonly(
          "C",
          [](const BrainView& b) -> py::object {
            const auto& c = b.owner->brain();
            if (const auto* d = dynamic_cast<const control::Dep*>(&c)) return py::cast(d->C());
            return matrix_of<control::Homeokinesis>(
                c, "C", [](const control::Homeokinesis& h) { return h.C(); });
          },
          "the controller matrix (m, n)")
      .def_property_readonly(
          "h",
          [](const BrainView& b) -> py::object {
            const auto& c = b.owner->brain();
            if (const auto* d = dynamic_cast<const control::Dep*>(&c)) return py::cast(d->h());
            return matrix_of<control::Homeokinesis>(
                c, "h", [](const control::Homeokinesis& h) { return h.h(); });
          },
          "the controller bias (m,)")
      .def_property_readonly(
          "A",
          [](const BrainView& b) {
            return matrix_of<control::Homeokinesis>(
                b.owner->brain(), "A", [](const control::Homeokinesis& h) { return h.A(); });
          },
          "the self-model's response matrix (n, m) (homeokinesis)")
      .def_property_readonly(
          "S",
          [](const BrainView& b) {
            return matrix_of<control::Homeokinesis>(
                b.owner->brain(), "S", [](const control::Homeokinesis& h) { return h.S(); });
          },
          "the self-model's sensor matrix (n, n) (homeokinesis)")
      .def_property_readonly(
          "b",
          [](const BrainView& b) {
            return matrix_of<control::Homeokinesis>(
                b.owner->brain(), "b", [](const control::Homeokinesis& h) { return h.b(); });
          },
          "the self-model's bias (n,) (homeokinesis)")
      .def_property_readonly(
          "M",
          [](const BrainView& b) {
            return matrix_of<control::Dep>(b.owner->brain(), "M",
                                           [](const control::Dep& d) { return d.M(); });
          },
          "the inverse model (m, n) (dep)")
      .def(
          "state_json",
          [](const BrainView& b) {
            const auto* s = control::capability<const control::Savable>(b.owner->brain());
            return s ? s->state_json() : std::string("{}");
          },
          "everything the brain has learned, as the JSON text a checkpoint holds");

  py::class_<PyExperiment>(m, "Experiment", "a bundled program's experiment (playful.Experiment)")
      .def(py::init<const std::string&, std::uint64_t,
                    const std::vector<std::pair<std::string, std::string>>&>(),
           py::arg("name"), py::arg("seed"), py::arg("sets"),
           "program `name`, `seed`, settings [(key, text)] as --set takes them")
      .def("step", &PyExperiment::step, py::arg("n") = 1, "n control steps, without the GIL")
      .def_property_readonly(
          "time", [](const PyExperiment& x) { return x.e().time(); }, "simulated time, s")
      .def_property_readonly(
          "steps", [](const PyExperiment& x) { return x.e().control_steps(); },
          "control steps taken")
      .def_property_readonly(
          "physics_steps", [](const PyExperiment& x) { return x.e().world().steps(); },
          "physics steps taken")
      .def_property_readonly(
          "control_period", [](const PyExperiment& x) { return x.e().control_period(); },
          "simulated time of one control step, s")
      .def_property_readonly(
          "sensors", [](const PyExperiment& x) { return to_array(x.e().sensors()); },
          "the sensor values of the last step as the body gave them, (n,) float64, a copy")
      .def_property_readonly(
          "noisy_sensors", [](const PyExperiment& x) { return to_array(x.e().noisy_sensors()); },
          "the sensor values with the noise, what the controller saw, (n,) float64, a copy")
      .def_property_readonly(
          "motors", [](const PyExperiment& x) { return to_array(x.e().motors()); },
          "the motor values of the last step, (m,) float64, a copy")
      .def_property_readonly(
          "sensor_names", [](const PyExperiment& x) { return x.e().robot().sensor_names(); },
          "the sensors' names")
      .def_property_readonly(
          "motor_names", [](const PyExperiment& x) { return x.e().robot().motor_names(); },
          "the motors' names")
      .def_property_readonly(
          "robot", [](const PyExperiment& x) { return x.e().robot().name(); }, "the body's name")
      .def_property_readonly(
          "program", [](const PyExperiment& x) { return x.info().name; }, "the program's name")
      .def_property_readonly("seed", &PyExperiment::seed, "the seed")
      .def_property_readonly(
          "position",
          [](const PyExperiment& x) { return to_array(x.e().robot().main_body().position()); },
          "the main body's position, (3,) m")
      .def_property_readonly(
          "velocity",
          [](const PyExperiment& x) {
            return to_array(x.e().robot().main_body().linear_velocity());
          },
          "the main body's linear velocity, (3,) m/s")
      .def_property_readonly(
          "angular_velocity",
          [](const PyExperiment& x) {
            return to_array(x.e().robot().main_body().angular_velocity());
          },
          "the main body's angular velocity, (3,) rad/s, world frame")
      .def_property_readonly(
          "rewarded",
          [](const PyExperiment& x) { return x.e().find<sim::RewardHook>() != nullptr; },
          "True when a reward scales the learning")
      .def_property_readonly(
          "reward",
          [](const PyExperiment& x) {
            const auto* r = x.e().find<sim::RewardHook>();
            return r ? r->reward() : 0.0;
          },
          "the reward of the last step (0 without one)")
      .def_property_readonly(
          "learning_factor",
          [](const PyExperiment& x) {
            const auto* r = x.e().find<sim::RewardHook>();
            return r ? r->factor() : 1.0;
          },
          "the factor on the brain's next learning step: 1 - reward.gain tanh(mean reward)")
      .def_property_readonly(
          "memory",
          [](const PyExperiment& x) -> py::object {
            const auto* hook = x.e().find<sim::MemoryHook>();
            if (!hook) return py::none();
            const auto* memory = &hook->memory();
            py::dict d;
            d["windows"] = memory->windows();
            d["replay_windows"] = memory->replay_windows();
            d["kept"] = memory->kept();
            d["snapshots"] = memory->entries().size();
            d["baseline"] = memory->baseline();
            d["deviation"] = memory->deviation();
            d["active"] = memory->active();
            d["gain"] = memory->gain();
            py::list values;
            for (const auto& e : memory->entries()) values.append(e.value);
            d["values"] = values;
            return d;
          },
          "the behaviour memory now (memory.enabled), a dict: windows judged, replay_windows, "
          "kept, snapshots, baseline, deviation, the snapshot replayed (active, -1: none), its "
          "gain and the snapshots' values; None without the memory")
      .def_property_readonly(
          "brain", [](PyExperiment& x) { return BrainView{&x}; }, py::keep_alive<0, 1>(),
          "the program's brain (its matrices as copies)")
      .def_property_readonly("python_controller", &PyExperiment::python_controller,
                             "True while a Python controller drives")
      .def("inspectables", &PyExperiment::inspectables,
           "the series.csv row now, as a dict by column name")
      .def("_record", &PyExperiment::record, py::arg("n"), py::arg("every"),
           "n steps, a row (as inspectables) after every `every`: an array (rows, columns)")
      .def_property_readonly("columns", &PyExperiment::columns, "the series.csv column names")
      .def("render", &PyExperiment::render, py::arg("width") = 640, py::arg("height") = 480,
           "the frame --frames would draw now, (height, width, 3) uint8")
      .def("save", &PyExperiment::save, py::arg("path"), "the state as checkpoint.json")
      .def("restore", &PyExperiment::restore, py::arg("path"),
           "continues from a checkpoint.json of the same program, seed and parameters")
      .def("set_controller", &PyExperiment::set_controller, py::arg("fn"),
           "drives the robot with fn(x) -> y from the next step on; None: the brain again")
      .def("set_teacher", &PyExperiment::set_teacher, py::arg("fn"), py::arg("gain") = 1.0,
           "teaches the brain fn(experiment) -> motor target or None before each step at gain")
      .def_property_readonly(
          "teaching_gain",
          [](const PyExperiment& x) {
            const auto* t = x.teaching();
            return t ? t->gain() : 0.0;
          },
          "the teaching gain given before the last step (0: none)")
      .def_property_readonly(
          "teaching_target",
          [](const PyExperiment& x) {
            const auto* t = x.teaching();
            return t ? to_array(t->target())
                     : to_array(std::vector<double>(x.e().robot().motor_count(), 0.0));
          },
          "the motor target given before the last step, (m,) float64 (valid when teaching_gain > "
          "0)")
      .def("set_reward", &PyExperiment::set_reward, py::arg("fn"),
           "scales the learning by fn(experiment) -> reward after each step; None: reward.*")
      .def(
          "params", [](const PyExperiment& x) { return param_listing(x.params()); },
          "the parameters, as playful.params lists them");
}

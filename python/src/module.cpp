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
#include "playful/render/image.hpp"
#include "playful/render/renderer.hpp"
#include "playful/robots/programs.hpp"
#include "playful/sim/core/guide.hpp"
#include "playful/sim/core/memory.hpp"
#include "playful/sim/core/reward.hpp"
#include "playful/sim/output/checkpoint.hpp"
#include "playful/sim/output/recorder.hpp"

namespace py = pybind11;

#include "experiment.hpp"
#include "support.hpp"

namespace py = pybind11;
using namespace playful;
using namespace playful::python;

namespace {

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
      set_diverged({d.what(), d.time(), d.body().empty() ? std::nullopt : std::optional(d.body())});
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
  m.def(
      "save_png",
      [](const std::string& path,
         const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& image) {
        // an (height, width, 3) RGB array, as Experiment.render gives it
        if (image.ndim() != 3 || image.shape(2) != 3 || image.shape(0) < 1 || image.shape(1) < 1)
          throw py::value_error("save_png: the image must be a (height, width, 3) uint8 array");
        render::Image im;
        im.height = static_cast<int>(image.shape(0));
        im.width = static_cast<int>(image.shape(1));
        im.rgb.assign(image.data(), image.data() + image.size());
        render::write_png(path, im);
      },
      py::arg("path"), py::arg("image"),
      "writes an (height, width, 3) uint8 RGB image (Experiment.render's) as a PNG file");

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

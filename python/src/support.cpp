// support.cpp: the lock, playful.Diverged and the numpy conversions of support.hpp.
#include "support.hpp"

#include <cmath>

#include "playful/errors.hpp"

namespace playful::python {

std::recursive_mutex& ode_lock() {
  static std::recursive_mutex lock;
  return lock;
}

PyObject* g_diverged = nullptr;

void set_diverged(const StepDiverged& d) {
  py::object exc = py::reinterpret_borrow<py::object>(g_diverged)(d.message);
  exc.attr("time") = d.time;
  exc.attr("body") = d.body ? py::object(py::str(*d.body)) : py::object(py::none());
  PyErr_SetObject(g_diverged, exc.ptr());
}

py::array_t<double> to_array(std::span<const double> v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::array_t<double> to_array(const Vec3& v) { return to_array(std::span<const double>(v)); }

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

}  // namespace playful::python

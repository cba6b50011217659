// errors.hpp: the two kinds of trouble a run reports to its user, as opposed to programmer
// errors (std::logic_error, std::invalid_argument). Header-only, standard library only.
#pragma once

#include <stdexcept>

namespace playful {

/// Bad user input: an unknown name, a malformed or out-of-range value, an unusable file or
/// folder. Programs print what() as one line "error: ..." and exit 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The numbers of a run went bad: a value that is not finite where one must be (a sensor, a
/// body's state) or a body that exploded. Programs stop the run, still write its summary, and
/// exit 3. physics::DivergenceError is one.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace playful

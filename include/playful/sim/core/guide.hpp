// guide.hpp: guided self-organisation by teaching (docs/guided.md). A cross-motor coupling gives
// the brain, before each control step, a motor target built from its own last commands, and the
// brain adds a step towards it to its own learning (control::Controller::set_motor_teaching): a
// soft symmetry constraint, such as a travelling wave along a snake. A teacher written in C++
// (Experiment::set_teacher) gives any motor target instead.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "playful/control/coupling.hpp"
#include "playful/params.hpp"

namespace playful::sim {

class Experiment;

/// A teacher: the experiment's state before a control step -> the motor target written into
/// `target` (m values) and the teaching gain returned (0: no teaching this step). It must not
/// allocate.
using TeacherFunction = std::function<double(const Experiment&, std::span<double> target)>;

/// Which cross-motor coupling teaches the brain.
enum class CouplingKind {
  none,   ///< no coupling
  shift,  ///< motor i copies motor (i + guide.shift) mod m: a travelling wave along a chain
  perm    ///< motor i copies motor guide.perm[i]: any pairing, e.g. of a gait's legs
};

/// Parameters of the teaching (the `guide.` keys).
struct GuideConfig {
  CouplingKind coupling = CouplingKind::none;  ///< the cross-motor coupling; none: no teaching
  int shift = 1;                               ///< shift: the source of motor i is i + shift
  std::vector<double> perm;  ///< perm: the source motor of each motor (m whole numbers)
  int delay = 1;             ///< the source's command of this many control steps before
  int sign = 1;              ///< 1: copy the source's command; -1: its opposite (0 is refused)
  double threshold = 0.4;    ///< a source command weaker than this pulls nothing
  double gain = 1.0;         ///< the teaching's strength against the brain's own step
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "guide") const;
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "guide");
  /// the coupling of m motors, or none; throws InputError when guide.perm does not fit m
  std::optional<control::MotorCoupling> coupling_for(std::size_t m,
                                                     const std::string& prefix = "guide") const;
};

}  // namespace playful::sim

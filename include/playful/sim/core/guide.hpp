// guide.hpp: guided self-organisation by teaching (docs/guided.md), as hooks. A cross-motor
// coupling (CouplingHook) gives the brain, before each control step, a motor target built from
// its own last commands, and the brain adds a step towards it to its own learning
// (control::Teachable): a soft symmetry constraint, such as a travelling wave along a snake. A
// teacher written in C++ or Python (TeacherHook) gives any motor target instead.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "playful/control/coupling.hpp"
#include "playful/params.hpp"
#include "playful/sim/core/hook.hpp"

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

/// The cross-motor coupling of GuideConfig as a hook: before every control step but the first it
/// remembers the last motor commands and teaches the brain the coupling's targets at the
/// config's gain. Saves the remembered commands.
class CouplingHook final : public TeachingHook {
 public:
  /// the hook's name
  static constexpr std::string_view kName = "coupling";
  /// the coupling of `config` for m motors; throws InputError when it has none or it does not
  /// fit m
  CouplingHook(const GuideConfig& config, std::size_t m);
  std::string_view name() const override { return kName; }
  HookState state() const override;
  void restore(const HookState& state) override;
  /// the coupling
  const control::MotorCoupling& coupling() const { return coupling_; }

 protected:
  double teach_now(const Experiment& experiment, std::span<double> target) override;
  std::string needs() const override { return "guide.coupling: the teaching needs"; }

 private:
  GuideConfig cfg_;
  control::MotorCoupling coupling_;
};

/// A teacher function as a hook, for a program's own teaching (C++ or Python). Added after the
/// other hooks, it runs after them before control and its target and gain replace theirs, a
/// gain of 0 included (no teaching that step).
class TeacherHook final : public TeachingHook {
 public:
  /// the hook's name
  static constexpr std::string_view kName = "teacher";
  /// teaches with `teacher` (not empty)
  explicit TeacherHook(TeacherFunction teacher);
  std::string_view name() const override { return kName; }

 protected:
  double teach_now(const Experiment& experiment, std::span<double> target) override;
  std::string needs() const override { return "teacher: the teaching needs"; }

 private:
  TeacherFunction fn_;
};

}  // namespace playful::sim

// setup.hpp: a program as a set-up: its configs with its own defaults, how it builds its parts,
// and its main. A robot of one's own is a body class, a BodySetup of it and one call:
//
//   int main(int argc, char** argv) {
//     playful::sim::BodySetup<Inchworm, playful::physics::FlatFloor> setup("inchworm");
//     setup.experiment.noise.strength = 0.05;            // the program's own defaults
//     return playful::sim::program_main({"my_robot", "an inchworm", "60s"}, setup, argc, argv);
//   }
//
// The bundled programs are set-ups in robots/<name>/program.cpp, each registered there by one
// PLAYFUL_PROGRAM line (playful/robots/programs.hpp lists them).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "playful/control/controller.hpp"
#include "playful/physics/arena.hpp"
#include "playful/physics/robot.hpp"
#include "playful/physics/world.hpp"
#include "playful/sim/analysis/metrics.hpp"
#include "playful/sim/analysis/modes.hpp"
#include "playful/sim/app/program.hpp"
#include "playful/sim/app/program_info.hpp"
#include "playful/sim/core/brains.hpp"
#include "playful/sim/core/experiment.hpp"
#include "playful/sim/core/mechanisms.hpp"

namespace playful::sim {

/// The parts of one experiment as a set-up builds them, owned together. The members are
/// declared in the order they are built and are destroyed in reverse.
struct Assembly {
  std::unique_ptr<physics::World> world;            ///< the world
  std::unique_ptr<physics::Arena> arena;            ///< the arena (built before the robot)
  std::unique_ptr<physics::Robot> robot;            ///< the body
  std::unique_ptr<control::Controller> controller;  ///< the brain (make_brain's choice)
  std::unique_ptr<Experiment> experiment;           ///< the loop over the parts above
  std::vector<std::unique_ptr<Metric>> metrics;     ///< the program's own metrics, in order
  MechanismsConfig mechanisms;  ///< the mechanisms' settings the experiment's hooks came from
};

/// A program's configs and how it builds its parts. bind() first, then build() or run() as
/// often as needed (each with the configs' current values).
class ProgramSetup {
 public:
  virtual ~ProgramSetup() = default;
  /// binds every config to program.params() and sets the program's own defaults of the shared
  /// configs (the camera's distance, the mode rules); the configs must outlive `program`'s use
  virtual void bind(Program& program) = 0;
  /// true when the program has a physics world (every bundled program but one_dim): build() works
  virtual bool has_world() const { return true; }
  /// builds the world, arena, robot, brain, the Experiment with its hooks and the program's
  /// metrics from the configs' current values; throws InputError on a body's bad input,
  /// std::logic_error for a program without a world
  virtual Assembly build(std::uint64_t seed) const = 0;
  /// the body of the program's main: build(run.seed()), add the metrics, run.execute(); returns
  /// the exit status (one_dim runs its own loop)
  virtual int run(Run& run) const;
};

/// Makes one of a program's metrics for the parts of a run (null: none for these parts).
using MetricMaker = std::function<std::unique_ptr<Metric>(const Assembly&)>;

/// The usual program with a world: a body of type RobotType on an arena of type ArenaType,
/// driven by the brain of a BrainConfig, with the standard mechanisms, the program's metrics and
/// its mode rules. RobotType is built as RobotType(World&, const RobotType::Config&), ArenaType
/// as ArenaType(World&, const ArenaType::Config&); each Config has bind(ParamTable&, prefix).
/// The configs are public: a set-up sets its own defaults on them before bind().
template <class RobotType, class ArenaType>
class BodySetup final : public ProgramSetup {
 public:
  physics::WorldConfig world;        ///< "world.*"
  typename RobotType::Config body;   ///< "<body_prefix>.*"
  typename ArenaType::Config arena;  ///< "arena.*"
  BrainConfig brain;                 ///< "brain.*": the body's own brain defaults
  ExperimentConfig experiment;       ///< "experiment.*", "noise.*"
  MechanismsConfig mechanisms;       ///< "reward.*", "guide.*", "memory.*"
  std::string body_prefix;           ///< the body's parameter prefix, e.g. "dog"
  std::vector<MetricMaker> metrics;  ///< the program's metrics, made for every run
  /// the mode rules of the body (bound under "modes."); the generic ones by default
  std::unique_ptr<ModeRulesKind> modes = std::make_unique<GenericModes>();
  std::optional<double> camera_distance, camera_height;  ///< the program's own camera defaults

  /// the body's parameters are bound under `prefix`
  explicit BodySetup(std::string prefix) : body_prefix(std::move(prefix)) {}

  void bind(Program& program) override {
    if (camera_distance) program.camera().distance = *camera_distance;
    if (camera_height) program.camera().height = *camera_height;
    program.set_mode_rules(*modes);
    world.bind(program.params());
    body.bind(program.params(), body_prefix);
    arena.bind(program.params(), "arena");
    brain.bind(program.params());
    experiment.bind(program.params());
    mechanisms.bind(program.params());
  }

  Assembly build(std::uint64_t seed) const override {
    // the order every program builds its parts in (the collision space's order follows it)
    Assembly a;
    a.world = std::make_unique<physics::World>(world, seed);
    a.arena = std::make_unique<ArenaType>(*a.world, arena);
    a.robot = std::make_unique<RobotType>(*a.world, body);
    a.controller = make_brain(a.robot->sensor_count(), a.robot->motor_count(), brain);
    a.experiment = std::make_unique<Experiment>(*a.world, *a.robot, *a.controller, a.arena.get(),
                                                experiment, seed);
    mechanisms.add_hooks(*a.experiment, seed);
    a.mechanisms = mechanisms;
    for (const auto& make : metrics)
      if (auto m = make(a)) a.metrics.push_back(std::move(m));
    return a;
  }
};

/// A program's whole main over `setup`: binds it, parses the command line and runs it
/// (Program::main). Returns the exit status.
int program_main(const ProgramInfo& info, ProgramSetup& setup, int argc, char** argv);

/// The same through Program::execute: bad input throws InputError with the message that main
/// prints after "error: ", instead of printing it (for in-process callers).
int program_execute(const ProgramInfo& info, ProgramSetup& setup, int argc, char** argv);

}  // namespace playful::sim

/// Registers a bundled program where its set-up is defined, at global scope in a source file of
/// robots/: PLAYFUL_PROGRAM(name, "description", "default simtime", make); with make a function
/// returning std::unique_ptr<ProgramSetup>. The build makes the program's executable
/// <build>/bin/<name> from it and lists it in playful::sim::bundled_programs().
#define PLAYFUL_PROGRAM(name, description, simtime, make) \
  ::playful::sim::ProgramInfo playful_program_##name();   \
  ::playful::sim::ProgramInfo playful_program_##name() {  \
    return {#name, description, simtime, make};           \
  }                                                       \
  static_assert(true, "a PLAYFUL_PROGRAM line ends with ;")

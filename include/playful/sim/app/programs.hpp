// programs.hpp: the bundled experiment programs (dog_barriers, sphere, ...) as library calls.
// Each program's configs, its defaults and how it builds its parts live here once, so that its
// main (simulations/<name>/main.cpp), the Python module and the tests build exactly the same
// experiment from the same parameters:
//
//   const auto& info = playful::sim::bundled_program("sphere");
//   playful::sim::Program program(info.name, info.description, info.default_simtime);
//   auto setup = info.make();
//   setup->bind(program);       // the program's configs and defaults, bound to program.params()
//   program.bind_shared();      // render.*, camera.*, video.*, metrics.*, modes.*
//   program.params().set("world.gravity", "9.81");
//   program.params().validate();
//   auto parts = setup->build(seed);   // world, arena, robot, brain, Experiment, metrics
//   parts.experiment->step();
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "playful/control/controller.hpp"
#include "playful/physics/arena.hpp"
#include "playful/physics/robot.hpp"
#include "playful/physics/world.hpp"
#include "playful/sim/analysis/metrics.hpp"
#include "playful/sim/app/program.hpp"
#include "playful/sim/core/experiment.hpp"
#include "playful/sim/core/mechanisms.hpp"

namespace playful::sim {

/// The parts of one experiment as a bundled program builds them, owned together. The members
/// are declared in the order they are built and are destroyed in reverse.
struct Assembly {
  std::unique_ptr<physics::World> world;            ///< the world
  std::unique_ptr<physics::Arena> arena;            ///< the arena (built before the robot)
  std::unique_ptr<physics::Robot> robot;            ///< the body
  std::unique_ptr<control::Controller> controller;  ///< the brain (make_brain's choice)
  std::unique_ptr<Experiment> experiment;           ///< the loop over the parts above
  MechanismsConfig mechanisms;  ///< the mechanisms' settings the experiment's hooks came from
  std::vector<std::unique_ptr<Metric>> metrics;  ///< the program's own metrics, in order
};

/// A bundled program's configs and how it builds its parts. Made by ProgramInfo::make; bind()
/// first, then build() or run() as often as needed (each with the configs' current values).
class ProgramSetup {
 public:
  virtual ~ProgramSetup() = default;
  /// binds every config to program.params() and sets the program's own defaults of the shared
  /// configs (the camera's distance, say); the configs must outlive `program`'s table use
  virtual void bind(Program& program) = 0;
  /// true when the program has a physics world (every program but one_dim): build() works
  virtual bool has_world() const { return true; }
  /// builds the world, arena, robot, brain, the Experiment and the program's metrics from the
  /// configs' current values; throws InputError on a body's bad input, std::logic_error for a
  /// program without a world
  virtual Assembly build(std::uint64_t seed) const = 0;
  /// the body of the program's main: build(run.seed()), add the metrics, run.execute(); returns
  /// the exit status (one_dim runs its own loop)
  virtual int run(Run& run) const;
};

/// A bundled program: name, one-line description, default --simtime, and its setup.
struct ProgramInfo {
  std::string name;             ///< the program's name (its binary, its default out/<name>)
  std::string description;      ///< one line, as --help shows it
  std::string default_simtime;  ///< --simtime's default, e.g. "10m"
  std::function<std::unique_ptr<ProgramSetup>()> make;  ///< a fresh setup, its configs defaulted
};

/// Every bundled program, in the order of the README's table.
const std::vector<ProgramInfo>& bundled_programs();

/// The bundled program named `name`; throws InputError naming the known ones otherwise.
const ProgramInfo& bundled_program(const std::string& name);

/// The whole main of the bundled program `name` (Program::main over its setup's run()).
int bundled_main(const std::string& name, int argc, char** argv);

/// The same as bundled_main, but through Program::execute: bad input throws InputError with the
/// message that main() prints after "error: ", instead of printing it (for in-process callers).
int bundled_execute(const std::string& name, int argc, char** argv);

}  // namespace playful::sim

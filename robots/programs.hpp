// programs.hpp: the bundled programs (dog_barriers, sphere, ...), each registered by a
// PLAYFUL_PROGRAM line beside its set-up in robots/<name>/program.cpp. Their mains, the Python
// module and the tests build exactly the same experiment from the same parameters (with
// playful/sim/app/setup.hpp for the set-up's type):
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

#include <string>
#include <vector>

#include "playful/sim/app/program_info.hpp"

namespace playful::sim {

/// Every bundled program, by name.
const std::vector<ProgramInfo>& bundled_programs();

/// The bundled program named `name`; throws InputError naming the known ones otherwise.
const ProgramInfo& bundled_program(const std::string& name);

/// The whole main of the bundled program `name` (program_main over a fresh set-up).
int bundled_main(const std::string& name, int argc, char** argv);

/// The same as bundled_main, but through Program::execute: bad input throws InputError with the
/// message that main() prints after "error: ", instead of printing it (for in-process callers).
int bundled_execute(const std::string& name, int argc, char** argv);

}  // namespace playful::sim

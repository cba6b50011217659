// setup.cpp: a set-up's run and a program's main over a set-up.
#include "playful/sim/app/setup.hpp"

namespace playful::sim {

int ProgramSetup::run(Run& run) const {
  Assembly parts = build(run.seed());
  for (auto& m : parts.metrics) run.add_metric(*m);
  return run.execute(*parts.experiment);
}

namespace {
// Program::main or Program::execute over the set-up
int main_of(const ProgramInfo& info, ProgramSetup& setup, int argc, char** argv, bool throwing) {
  Program program(info.name, info.description, info.default_simtime);
  if (!setup.has_world()) program.set_worldless();
  setup.bind(program);
  auto body = [&setup](Run& run) { return setup.run(run); };
  return throwing ? program.execute(argc, argv, body) : program.main(argc, argv, body);
}
}  // namespace

int program_main(const ProgramInfo& info, ProgramSetup& setup, int argc, char** argv) {
  return main_of(info, setup, argc, argv, false);
}

int program_execute(const ProgramInfo& info, ProgramSetup& setup, int argc, char** argv) {
  return main_of(info, setup, argc, argv, true);
}

}  // namespace playful::sim

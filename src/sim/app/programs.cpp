// programs.cpp: the bundled programs' registry and their mains (src/sim/programs/ holds their
// set-ups).
#include "playful/sim/app/programs.hpp"

#include "sim/app/programs/setups.hpp"

namespace playful::sim {

int ProgramSetup::run(Run& run) const {
  Assembly parts = build(run.seed());
  for (auto& m : parts.metrics) run.add_metric(*m);
  return run.execute(*parts.experiment);
}

const std::vector<ProgramInfo>& bundled_programs() {
  static const std::vector<ProgramInfo> programs{
      {"dog_barriers", "the dog in the concentric barrier arena, driven by the homeokinetic brain",
       "10m", programs::dog_barriers},
      {"hippodog", "the spherical-trunk dog without support in the barrier arena", "10m",
       programs::hippodog},
      {"snake", "a snake (planar, servo3d, flatfoot or hurling) on a flat floor", "5m",
       programs::snake},
      {"sphere", "the spherical robot in a walled square arena", "3m", programs::sphere},
      {"wheeled", "the two-wheeled robot in a walled square arena", "3m", programs::wheeled},
      {"stamper", "the rocking stamper on a flat floor", "5m", programs::stamper},
      {"long_snake", "the long snake (25 servos, alternating axes) on a flat floor", "5m",
       programs::long_snake},
      {"hexapod", "the hexapod on a flat floor, driven by the homeokinetic brain", "5m",
       programs::hexapod},
      {"one_dim", "the one-dimensional homeokinetic loop x' = tanh(c x + h) + noise", "20000steps",
       programs::one_dim},
      {"crawler", "three capsules on two servos on a flat floor, driven by the homeokinetic brain",
       "60s", programs::crawler},
  };
  return programs;
}

const ProgramInfo& bundled_program(const std::string& name) {
  std::string known;
  for (const auto& p : bundled_programs()) {
    if (p.name == name) return p;
    known += (known.empty() ? "" : ", ") + p.name;
  }
  throw InputError("unknown program '" + name + "' (one of " + known + ")");
}

namespace {
// Program::main or Program::execute over the program's setup
int bundled(const std::string& name, int argc, char** argv, bool throwing) {
  const ProgramInfo& info = bundled_program(name);
  Program program(info.name, info.description, info.default_simtime);
  const auto setup = info.make();
  setup->bind(program);
  auto body = [&setup](Run& run) { return setup->run(run); };
  return throwing ? program.execute(argc, argv, body) : program.main(argc, argv, body);
}
}  // namespace

int bundled_main(const std::string& name, int argc, char** argv) {
  return bundled(name, argc, argv, false);
}

int bundled_execute(const std::string& name, int argc, char** argv) {
  return bundled(name, argc, argv, true);
}

}  // namespace playful::sim

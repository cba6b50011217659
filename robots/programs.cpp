// programs.cpp: the bundled programs by name; the list itself is generated from the
// PLAYFUL_PROGRAM lines of robots/ (robots/CMakeLists.txt).
#include "playful/robots/programs.hpp"

#include <algorithm>

#include "playful/errors.hpp"
#include "playful/sim/app/setup.hpp"

namespace playful::sim {

// the registered programs, in the generated file's order
std::vector<ProgramInfo> registered_programs();

const std::vector<ProgramInfo>& bundled_programs() {
  static const std::vector<ProgramInfo> programs = [] {
    auto list = registered_programs();
    std::sort(list.begin(), list.end(),
              [](const ProgramInfo& a, const ProgramInfo& b) { return a.name < b.name; });
    return list;
  }();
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

int bundled_main(const std::string& name, int argc, char** argv) {
  const ProgramInfo& info = bundled_program(name);
  const auto setup = info.make();
  return program_main(info, *setup, argc, argv);
}

int bundled_execute(const std::string& name, int argc, char** argv) {
  const ProgramInfo& info = bundled_program(name);
  const auto setup = info.make();
  return program_execute(info, *setup, argc, argv);
}

}  // namespace playful::sim

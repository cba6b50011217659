// program_info.hpp: a program by name: its description, its default --simtime and how to make
// its set-up (setup.hpp). Light on purpose: the programs' generated mains include only this.
#pragma once

#include <functional>
#include <memory>
#include <string>

namespace playful::sim {

class ProgramSetup;

/// A program: name, one-line description, default --simtime, and how to make its set-up.
struct ProgramInfo {
  std::string name;             ///< the program's name (its binary, its default out/<name>)
  std::string description;      ///< one line, as --help shows it
  std::string default_simtime;  ///< --simtime's default, e.g. "10m"
  std::function<std::unique_ptr<ProgramSetup>()> make;  ///< a fresh set-up, its defaults set
};

}  // namespace playful::sim

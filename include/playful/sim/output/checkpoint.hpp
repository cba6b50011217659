// checkpoint.hpp: a run's complete state at one control step, written by --checkpoint-every as
// checkpoint.json and read by --resume. A resumed run continues bit for bit: the world (bodies,
// servo targets, ODE's random state, the collision order), the robot's own state (its sensors'
// last readings), the loop (step count, hold, noise generator and means), the controller (its
// state_json), each hook's own section and the recorder's row schedule are all saved exactly. The
// metrics are not saved: a resumed run's metrics describe the resumed part.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "playful/params.hpp"
#include "playful/physics/world.hpp"
#include "playful/sim/core/experiment.hpp"

namespace playful::sim {

/// What checkpoint.json holds.
struct Checkpoint {
  int version = 2;         ///< the format's version: 2, or 1 read from an older file
  std::string program;     ///< the program that wrote it
  std::uint64_t seed = 0;  ///< its --seed
  std::vector<std::pair<std::string, std::string>>
      parameters;                    ///< every parameter as exact text, in table order
  std::string robot;                 ///< the robot's name
  std::vector<std::string> sensors;  ///< the robot's sensor names
  std::vector<std::string> motors;   ///< the robot's motor names
  /// the robot's own state (Robot::state()): empty for a robot without, and in a checkpoint from
  /// before the robots' state, whose robot then takes it from the restored world
  std::vector<double> robot_state;
  physics::WorldState world;   ///< the world's state
  ExperimentState experiment;  ///< the loop's state
  /// each hook's state by its name, in the experiment's order (a version 1 checkpoint's reward,
  /// coupling and memory members become sections "reward", "coupling" and "memory")
  std::vector<std::pair<std::string, HookState>> hooks;
  std::string controller;  ///< the controller's state_json() text ("{}" for a brain without)
  double next_record = 0;  ///< simulated time of the recorder's next row, s
  bool row_at_checkpoint = false;  ///< the recorder wrote a row at the checkpoint's step
};

/// The current state of a run.
Checkpoint capture_checkpoint(const Experiment& experiment, const std::string& program,
                              std::uint64_t seed, const ParamTable& params, double next_record,
                              bool row_at_checkpoint);

/// The checkpoint as JSON text (doubles in shortest round-trip form).
std::string checkpoint_json(const Checkpoint& checkpoint);

/// Reads checkpoint_json() text; throws InputError naming `source` and what is wrong (not JSON,
/// a missing or mistyped member, a wrong length, a value that is not finite).
Checkpoint parse_checkpoint(const std::string& text, const std::string& source);

/// Reads a checkpoint file; throws InputError when it cannot be read or is malformed.
Checkpoint read_checkpoint(const std::filesystem::path& file);

/// True for a parameter that shapes only the outputs, never the simulation: render.*, camera.*,
/// video.*, overlay.*, metrics.* and modes.*. A run may resume with other values of these.
bool presentation_parameter(std::string_view name);

/// Throws InputError naming the first difference between the checkpoint and this run: the
/// program, the seed or the value of a parameter that is not a presentation_parameter().
void check_checkpoint_run(const Checkpoint& checkpoint, const std::string& program,
                          std::uint64_t seed, const ParamTable& params, const std::string& source);

/// Checks the robot's name, sensors and motors against the checkpoint, then restores the world,
/// the robot's own state, the controller, the loop and each hook. Throws InputError on a mismatch
/// (before changing anything when the robot differs), and when the checkpoint has a hook this run
/// has not or lacks one it has (a version 1 checkpoint's sections of absent hooks are passed over).
void restore_checkpoint(const Checkpoint& checkpoint, Experiment& experiment,
                        const std::string& source);

}  // namespace playful::sim

// fuzz target: the restore readers. The input is read as a homeokinetic brain's saved state and
// as a checkpoint; a checkpoint that parses is restored into a crawler rig. Bad input may only
// ever throw InputError.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "playful/control/homeokinesis.hpp"
#include "playful/physics/arena.hpp"
#include "playful/robots/crawler/crawler.hpp"
#include "playful/sim/core/brains.hpp"
#include "playful/sim/core/experiment.hpp"
#include "playful/sim/output/checkpoint.hpp"

using namespace playful;

namespace {

// one crawler on a floor with the homeokinetic brain, made once
struct Rig {
  Rig()
      : world(physics::WorldConfig{}, 1),
        floor(world),
        robot(world),
        controller(sim::make_brain(robot.sensor_count(), robot.motor_count(), sim::BrainConfig{})),
        experiment(world, robot, *controller, &floor, sim::ExperimentConfig{}, 1) {}
  physics::World world;
  physics::FlatFloor floor;
  physics::Crawler robot;
  std::unique_ptr<control::Controller> controller;
  sim::Experiment experiment;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Rig rig;
  const std::string text(reinterpret_cast<const char*>(data), size);
  // the brain's own state file
  try {
    auto brain = control::Homeokinesis::from_state_json(text, "fuzz");
    control::capability<control::Savable>(*rig.controller)->restore_state_json(brain.state_json());
  } catch (const InputError&) {
  }
  // a checkpoint, restored into the rig when it parses
  try {
    const auto checkpoint = sim::parse_checkpoint(text, "fuzz");
    sim::restore_checkpoint(checkpoint, rig.experiment, "fuzz");
  } catch (const InputError&) {
  }
  return 0;
}

// experiment_rig.hpp (tests): a crawler on a floor driven by a chosen brain, two physics steps a
// control step: the experiment the loop's, the recorder's and the metrics' tests share.
#pragma once

#include <cstdint>
#include <memory>

#include "playful/physics/arena.hpp"
#include "playful/robots/crawler/crawler.hpp"
#include "playful/sim/core/brains.hpp"
#include "playful/sim/core/experiment.hpp"

namespace playful::test {

/// a crawler on a floor, its brain of `kind`, held for `hold` s at the start
struct Rig {
  explicit Rig(std::uint64_t seed, sim::BrainKind kind = sim::BrainKind::homeokinesis,
               double hold = 0)
      : world(physics::WorldConfig{}, seed), floor(world), robot(world) {
    brain.kind = kind;
    controller = sim::make_brain(robot.sensor_count(), robot.motor_count(), brain);
    cfg.hold_time = hold;
    cfg.control_interval = 2;
    experiment = std::make_unique<sim::Experiment>(world, robot, *controller, &floor, cfg, seed);
  }
  physics::World world;
  physics::FlatFloor floor;
  physics::Crawler robot;
  sim::BrainConfig brain;
  sim::ExperimentConfig cfg;
  std::unique_ptr<control::Controller> controller;
  std::unique_ptr<sim::Experiment> experiment;
};

}  // namespace playful::test

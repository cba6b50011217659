// setups.hpp (internal): the bundled programs' setups (src/sim/programs/), and the one way the
// programs with a world build their parts.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "playful/sim/app/programs.hpp"
#include "playful/sim/core/brains.hpp"
#include "playful/sim/core/mechanisms.hpp"

namespace playful::sim::programs {

/// A program with a world: a body of type RobotType on an arena of type ArenaType, driven by the
/// brain of a BrainConfig. Its configs are public so that a program's function sets their
/// defaults; bind() binds them in the programs' order (world, body, arena, brain, experiment).
template <class ArenaType, class ArenaConfig, class RobotType, class RobotConfig>
class BodyOnArena final : public ProgramSetup {
 public:
  physics::WorldConfig world;    ///< "world.*"
  RobotConfig body;              ///< "<body_prefix>.*"
  ArenaConfig arena;             ///< "arena.*"
  BrainConfig brain;             ///< "controller.*" and the other brains'
  ExperimentConfig experiment;   ///< "experiment.*", "noise.*"
  MechanismsConfig mechanisms;   ///< "reward.*", "guide.*", "memory.*"
  std::string body_prefix;       ///< the body's parameter prefix, e.g. "dog"
  bool barrier_metrics = false;  ///< report the barrier crossings (BarrierMetrics)
  bool fall_metrics = false;     ///< report falls and recoveries (FallMetrics)
  bool recovery_median = false;  ///< with fall_metrics: also the median recovery time
  /// report how the head keeps moving (HeadMotionMetrics) for the bodies this says yes to
  bool (*head_metrics)(const RobotConfig&) = nullptr;
  std::optional<double> camera_distance, camera_height;  ///< the program's own camera defaults

  /// the body's parameters are bound under `prefix`
  explicit BodyOnArena(std::string prefix) : body_prefix(std::move(prefix)) {}

  void bind(Program& program) override {
    if (camera_distance) program.camera().distance = *camera_distance;
    if (camera_height) program.camera().height = *camera_height;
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
    if (barrier_metrics) a.metrics.push_back(std::make_unique<BarrierMetrics>(*a.arena));
    if (fall_metrics) a.metrics.push_back(std::make_unique<FallMetrics>(0.3, 0.7, recovery_median));
    if (head_metrics && head_metrics(body))
      a.metrics.push_back(std::make_unique<HeadMotionMetrics>());
    return a;
  }
};

std::unique_ptr<ProgramSetup> dog_barriers();  ///< the dog_barriers program
std::unique_ptr<ProgramSetup> hippodog();      ///< the hippodog program
std::unique_ptr<ProgramSetup> snake();         ///< the snake program
std::unique_ptr<ProgramSetup> sphere();        ///< the sphere program
std::unique_ptr<ProgramSetup> wheeled();       ///< the wheeled program
std::unique_ptr<ProgramSetup> stamper();       ///< the stamper program
std::unique_ptr<ProgramSetup> long_snake();    ///< the long_snake program
std::unique_ptr<ProgramSetup> hexapod();       ///< the hexapod program
std::unique_ptr<ProgramSetup> one_dim();       ///< the one_dim program (no world)
std::unique_ptr<ProgramSetup> crawler();       ///< the crawler program

}  // namespace playful::sim::programs

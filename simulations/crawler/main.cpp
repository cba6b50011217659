// crawler: the smallest experiment. Three capsules on two servos lie on a flat floor, wired to
// the homeokinetic brain; left alone, the resting chain starts to wriggle.
#include <playful/physics/bodies/crawler.hpp>
#include <playful/playful.hpp>

int main(int argc, char** argv) {
  using namespace playful;
  sim::Program program(
      "crawler", "three capsules on two servos on a flat floor, driven by the homeokinetic brain",
      "60s");
  physics::WorldConfig world;
  physics::CrawlerConfig body;
  physics::FloorConfig floor;
  sim::BrainConfig brain;
  sim::ExperimentConfig experiment;
  world.bind(program.params());
  body.bind(program.params(), "crawler");
  floor.bind(program.params(), "arena");
  brain.bind(program.params());
  experiment.bind(program.params());

  return program.main(argc, argv, [&](sim::Run& run) {
    physics::World w(world, run.seed());
    physics::FlatFloor arena(w, floor);
    physics::Crawler robot(w, body);
    auto controller = sim::make_brain(robot.sensor_count(), robot.motor_count(), brain);
    sim::Experiment e(w, robot, *controller, &arena, experiment, run.seed());
    return run.execute(e);
  });
}

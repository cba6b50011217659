// long_snake: the long snake on a flat floor, driven by the homeokinetic brain from rest: 26
// capsules on 25 hinges whose axes alternate between the vertical and the lateral axis, so that
// the brain has 25 sensors and 25 motors. summary.json reports when it left rest and how far it
// went (docs/bodies.md, "Long snake").
#include <playful/physics/bodies/snake.hpp>
#include <playful/playful.hpp>

int main(int argc, char** argv) {
  using namespace playful;
  sim::Program program("long_snake", "the long snake (25 servos, alternating axes) on a flat floor",
                       "5m");
  // the program's defaults are sim::long_snake_setup (the benchmarks time the same setup)
  physics::WorldConfig world;
  physics::SnakeConfig snake;
  physics::FloorConfig floor;
  sim::BrainConfig brain;
  sim::ExperimentConfig experiment;
  sim::long_snake_setup(world, snake, brain, experiment);

  world.bind(program.params());
  snake.bind(program.params(), "snake");
  floor.bind(program.params(), "arena");
  brain.bind(program.params());
  experiment.bind(program.params());

  return program.main(argc, argv, [&](sim::Run& run) {
    physics::World w(world, run.seed());
    physics::FlatFloor arena(w, floor);
    physics::Snake body(w, snake);
    auto controller = sim::make_brain(body.sensor_count(), body.motor_count(), brain);
    sim::Experiment e(w, body, *controller, &arena, experiment, run.seed());
    return run.execute(e);
  });
}

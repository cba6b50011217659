// snake: a snake on a flat floor, driven by the homeokinetic brain from rest. Four snakes by
// --set snake.kind=planar|servo3d|flatfoot|hurling: the planar and 3D servo snakes, the
// flat-footed snake and the hurling snake (balls pushed at the head). The paper reports
// coiling, hurling and jumping modes; summary.json reports how far and how fast it went.
#include <playful/physics/bodies/snake.hpp>
#include <playful/playful.hpp>

int main(int argc, char** argv) {
  using namespace playful;
  sim::Program program("snake", "a snake (planar, servo3d, flatfoot or hurling) on a flat floor",
                       "5m");
  // the reference snakes (docs/bodies.md) under full gravity, coloured sensor noise 0.05,
  // the root normalisation that the dog uses, which keeps the learning steps bounded
  physics::WorldConfig world;
  physics::SnakeConfig snake;
  physics::FloorConfig floor;
  sim::BrainConfig brain;
  brain.homeokinesis.ctrl_norm = control::ErrorNorm::root;
  brain.homeokinesis.model_norm = control::ErrorNorm::root;
  sim::ExperimentConfig experiment;
  experiment.noise.strength = 0.05;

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

// sphere: the spherical robot in a walled square, rolled by three internal masses on sliders,
// driven by the homeokinetic brain from rest (3 motors, 6 sensors). The paper reports stable
// rolling modes emerging; summary.json reports the distance rolled and the mean speed.
#include <playful/physics/bodies/sphere.hpp>
#include <playful/playful.hpp>

int main(int argc, char** argv) {
  using namespace playful;
  sim::Program program("sphere", "the spherical robot in a walled square arena", "3m");
  // the rolling experiments' slider range (0.35 x diameter, docs/bodies.md), full gravity,
  // sensor noise 0.05, root normalisation of both learning steps
  physics::WorldConfig world;
  physics::SphereConfig sphere;
  sphere.range_fraction = 0.35;
  physics::WalledSquareConfig arena;
  arena.half_size = 4.0;
  arena.wall_height = 0.5;
  sim::BrainConfig brain;
  brain.homeokinesis.ctrl_norm = control::ErrorNorm::root;
  brain.homeokinesis.model_norm = control::ErrorNorm::root;
  sim::ExperimentConfig experiment;
  experiment.noise.strength = 0.05;

  world.bind(program.params());
  sphere.bind(program.params(), "sphere");
  arena.bind(program.params(), "arena");
  brain.bind(program.params());
  experiment.bind(program.params());

  return program.main(argc, argv, [&](sim::Run& run) {
    physics::World w(world, run.seed());
    physics::WalledSquare square(w, arena);
    // the body registers its spin friction as a world step hook
    physics::Sphere body(w, sphere);
    auto controller = sim::make_brain(body.sensor_count(), body.motor_count(), brain);
    sim::Experiment e(w, body, *controller, &square, experiment, run.seed());
    return run.execute(e);
  });
}

// hippodog: the dog with a spherical trunk and no support box, in the barrier arena. It can fall
// over and must get back onto its feet by itself; summary.json counts its falls and recoveries
// and the share of time spent fallen, besides the barrier crossings.
#include <playful/physics/bodies/dog.hpp>
#include <playful/playful.hpp>

int main(int argc, char** argv) {
  using namespace playful;
  sim::Program program("hippodog", "the spherical-trunk dog without support in the barrier arena",
                       "10m");
  // the published setup (docs/bodies.md, sim::dog_reference_setup)
  physics::WorldConfig world;
  sim::BrainConfig brain;
  sim::ExperimentConfig experiment;
  sim::dog_reference_setup(world, brain, experiment);
  // the hippodog body: a spherical trunk and no support box
  physics::DogConfig dog = physics::hippodog_config();
  physics::BarrierArenaConfig arena;

  world.bind(program.params());
  dog.bind(program.params(), "dog");
  arena.bind(program.params(), "arena");
  brain.bind(program.params());
  experiment.bind(program.params());

  return program.main(argc, argv, [&](sim::Run& run) {
    physics::World w(world, run.seed());
    physics::BarrierArena barriers(w, arena);
    physics::Dog body(w, dog);
    auto controller = sim::make_brain(body.sensor_count(), body.motor_count(), brain);
    sim::Experiment e(w, body, *controller, &barriers, experiment, run.seed());
    sim::BarrierMetrics crossing(barriers);
    sim::FallMetrics falls;
    run.add_metric(crossing);
    run.add_metric(falls);
    return run.execute(e);
  });
}

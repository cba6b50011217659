// my_robot: a body the library does not have, built from its parts. An "inchworm": a box body
// with two legs on hinge servos, on a flat floor, wired to the homeokinetic brain.
#include <playful/playful.hpp>

using namespace playful;

/// The inchworm's figures, every one settable with --set inchworm.NAME=VALUE.
struct InchwormConfig {
  double body_length = 0.6;  ///< m
  double leg_length = 0.3;   ///< m
  double power = 1.0;        ///< servo torque, N m
  /// registers the members with the program's parameter table
  void bind(ParamTable& t) {
    t.real("inchworm.body_length", body_length, 0.1, 5, "m", "length of the body box");
    t.real("inchworm.leg_length", leg_length, 0.05, 2, "m", "length of each leg");
    t.real("inchworm.power", power, 0.01, 100, "N m", "servo torque limit");
  }
};

/// A box with a front and a hind leg, each on a hinge servo about the lateral axis.
class Inchworm : public physics::ServoRobot {
 public:
  Inchworm(physics::World& world, const InchwormConfig& c) : ServoRobot(world, "inchworm") {
    const double z = c.leg_length + 0.05;
    auto& body = add_body({.name = "inchworm.body",
                           .shape = physics::Shape::box(c.body_length, 0.3, 0.1),
                           .mass = 1.0,
                           .pose = {{0, 0, z}},
                           .colour = {0.2f, 0.5f, 0.8f, 1}});
    // one leg at each end of the body, hanging down
    for (double side : {-1.0, 1.0}) {
      const double x = side * c.body_length / 2;
      auto& leg = add_body({.name = side < 0 ? "inchworm.hind_leg" : "inchworm.front_leg",
                            .shape = physics::Shape::capsule(0.04, c.leg_length),
                            .mass = 0.2,
                            .pose = {{x, 0, z - c.leg_length / 2}},
                            .colour = {0.9f, 0.5f, 0.2f, 1}});
      auto& hinge = add_hinge(leg, &body, {x, 0, z}, {0, 1, 0});
      add_servo(side < 0 ? "hind" : "front", hinge, 0,
                {.min = -1.0, .max = 1.0, .power = c.power, .damping = 0.05});
    }
  }
};

int main(int argc, char** argv) {
  sim::Program program("my_robot", "an inchworm from playful's parts, driven by the homeokinetic brain", "30s");
  physics::WorldConfig world;
  InchwormConfig body;
  sim::BrainConfig brain;
  sim::ExperimentConfig experiment;
  world.bind(program.params());
  body.bind(program.params());
  brain.bind(program.params());
  experiment.bind(program.params());

  return program.main(argc, argv, [&](sim::Run& run) {
    physics::World w(world, run.seed());
    physics::FlatFloor floor(w);
    Inchworm robot(w, body);
    auto controller = sim::make_brain(robot.sensor_count(), robot.motor_count(), brain);
    sim::Experiment e(w, robot, *controller, &floor, experiment, run.seed());
    return run.execute(e);
  });
}

// my_robot: a new experiment outside the library. An "inchworm" that the library does not have,
// built from boxes, capsules, hinges and servos, lies on a flat floor, wired to the homeokinetic
// brain. The program gets playful's whole command line (--simtime, --frames, --set, ...), writes
// series.csv, summary.json, modes.csv and the plots, and a metric of its own.
#include <playful/playful.hpp>

using namespace playful;

/// The inchworm's figures, each settable with --set inchworm.NAME=VALUE (see --params).
struct InchwormConfig {
  double body_length = 0.6;  ///< length of the body box, m
  double leg_length = 0.3;   ///< length of each leg, m
  double power = 1.0;        ///< servo torque limit, N m
  double range = 1.0;        ///< each leg swings within [-range, range], rad
  /// declares each member in one line: name, member, range, unit, description. --params,
  /// --set and validate() all work from these lines
  void bind(ParamTable& t, const std::string& p = "inchworm") {
    t.real(p + ".body_length", body_length, {0.1, 5}, "m", "length of the body box");
    t.real(p + ".leg_length", leg_length, {0.05, 2}, "m", "length of each leg");
    t.real(p + ".power", power, Range::positive(100), "N m", "servo torque limit");
    t.real(p + ".range", range, Range::open_closed(0, 2.5), "rad", "legs swing within +-range");
  }
};

/// A box with a hind and a front leg, each on a hinge servo about the lateral (y) axis.
/// 2 motors (the servo targets), 2 sensors (the measured leg angles); the main body is the box.
class Inchworm : public physics::ServoRobot {
 public:
  using Config = InchwormConfig;  ///< what sim::BodySetup binds and builds it from
  Inchworm(physics::World& world, const InchwormConfig& c) : ServoRobot(world, "inchworm") {
    validate_bound(c, "inchworm");         // each member against its declared range (InputError)
    const double z = c.leg_length + 0.05;  // height of the box's centre above the floor
    // the first body added is the main body: its pose stands for the robot's
    auto& body = add_body({.name = "inchworm.body",
                           .mass = 1.0,
                           .pose = {{0, 0, z}},
                           .geom = {.shape = physics::Shape::box(c.body_length, 0.3, 0.1),
                                    .colour = {0.2f, 0.5f, 0.8f, 1}}});
    // one leg at each end of the body, hanging down (capsules lie along their local z axis)
    for (double side : {-1.0, 1.0}) {
      const double x = side * c.body_length / 2;
      auto& leg = add_body({.name = side < 0 ? "inchworm.hind_leg" : "inchworm.front_leg",
                            .mass = 0.2,
                            .pose = {{x, 0, z - c.leg_length / 2}},
                            .geom = {.shape = physics::Shape::capsule(0.04, c.leg_length),
                                     .colour = {0.9f, 0.5f, 0.2f, 1}}});
      // the hinge at the top of the leg; the servo adds a motor and a sensor named "hind"/"front"
      auto& hinge = add_hinge(leg, &body, {x, 0, z}, {0, 1, 0});
      add_servo(side < 0 ? "hind" : "front", hinge, 0,
                {.min = -c.range, .max = c.range, .power = c.power, .damping = 0.05});
    }
  }
};

/// A metric of our own, reported in summary.json: how far the body went forward (along +x).
class ForwardMetric : public sim::Metric {
 public:
  void observe(const sim::Experiment& e) override {
    x_ = e.robot().main_body().position()[0];
    if (!started_) {
      x0_ = x_;
      started_ = true;
    }
  }
  void report(sim::MetricsSink& sink) const override { sink.number("forward_m", x_ - x0_); }

 private:
  double x0_ = 0, x_ = 0;
  bool started_ = false;
};

int main(int argc, char** argv) {
  // the inchworm on a flat floor: world.*, inchworm.*, arena.*, brain.*, experiment.*, ... are
  // bound from these configs, so --params lists them and --set changes them
  sim::BodySetup<Inchworm, physics::FlatFloor> setup("inchworm");
  // the program's own defaults
  setup.brain.homeokinesis.ctrl_norm = control::ErrorNorm::root;
  setup.brain.homeokinesis.model_norm = control::ErrorNorm::root;
  setup.experiment.noise.strength = 0.05;
  setup.camera_distance = 2.0;  // the follow camera, closer than for the dog
  setup.camera_height = 1.0;
  setup.metrics.push_back([](const sim::Assembly&) { return std::make_unique<ForwardMetric>(); });
  // runs --simtime; writes series.csv, summary.json, modes.csv, plots, frames, video
  return sim::program_main(
      {"my_robot", "an inchworm from playful's parts, driven by the homeokinetic brain", "60s"},
      setup, argc, argv);
}

// test_dep_pendulum.cpp: DEP on the simplest body, a pendulum on one servo. Left to itself from
// rest, the brain finds the body's own rhythm: it settles into a swing whose frequency is near
// the pendulum's resonance (measured on the same body, ringing after a push with the servo
// holding still), and keeps it.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "playful/control/controller.hpp"
#include "playful/control/dep.hpp"
#include "playful/physics/robot.hpp"
#include "playful/sim/core/experiment.hpp"

namespace {

using namespace playful;

// a 1 kg ball 0.5 m below a hinge about y fixed to the world, a torque servo on the hinge of
// `power` N m and `gain` (stiffness gain * power / range, range 2 rad)
struct Pendulum {
  physics::World world{physics::WorldConfig{}, 1};
  physics::ServoRobot robot{world, "pendulum"};
  physics::Body* bob_ = nullptr;
  explicit Pendulum(double power = 5.0, double gain = 3.0) {
    physics::BodySpec bob;
    bob.name = "pendulum.bob";
    bob.mass = 1.0;
    bob.pose.position = {0, 0, 1.0};
    bob.geom.shape = physics::Shape::sphere(0.05);
    physics::Body& b = robot.add_body(bob);
    bob_ = &b;
    physics::ServoConfig servo;
    servo.min = -1.0;
    servo.max = 1.0;
    servo.power = power;
    servo.gain = gain;
    servo.damping = 0.02;
    servo.mode = physics::ServoMode::pid;
    robot.add_servo("swing", robot.add_hinge(b, nullptr, {0, 0, 1.5}, {0, 1, 0}), 0, servo);
  }
  // the swing's frequency over the last `span` of `seconds`, from its zero crossings, Hz
  double frequency(control::Controller& brain, double seconds, double span, bool push,
                   double* amplitude = nullptr) {
    sim::ExperimentConfig ec;
    ec.noise.strength = push ? 0.0 : 0.05;
    sim::Experiment e(world, robot, brain, nullptr, ec, 1);
    // a push: 1 rad/s about the hinge (the ball 0.5 m below it moves at 0.5 m/s)
    if (push) bob_->set_velocity({-0.5, 0, 0}, {0, 1, 0});
    int crossings = 0;
    double first = -1, last = -1, prev = 0, peak = 0;
    while (e.time() < seconds) {
      e.step();
      const double x = e.sensors()[0];
      if (e.time() > seconds - span) {
        peak = std::max(peak, std::abs(x));
        if ((prev < 0) != (x < 0)) {
          if (first < 0) first = e.time();
          last = e.time();
          ++crossings;
        }
      }
      prev = x;
    }
    if (amplitude) *amplitude = peak;
    return crossings > 2 ? (crossings - 1) / 2.0 / (last - first) : 0.0;
  }
};

// the pendulum's resonance (pushed, the servo holding the target 0, it rings down) and the
// frequency and amplitude DEP settles into from rest, with only the sensor noise to start from
struct Swing {
  double resonance, dep, amplitude;
};
Swing swing(double power, double gain) {
  Pendulum passive(power, gain);
  control::ConstantController hold(1, 1);
  Swing s{passive.frequency(hold, 4.0, 4.0, true), 0, 0};
  Pendulum driven(power, gain);
  control::Dep brain(1, 1);
  s.dep = driven.frequency(brain, 60.0, 20.0, false, &s.amplitude);
  return s;
}

TEST(DepPendulum, SettlesIntoASwingNearItsOwnResonance) {
  // gravity alone would ring at sqrt(g / l) / 2 pi = 0.70 Hz; the servo's spring adds to it
  const Swing soft = swing(5.0, 3.0);
  EXPECT_GT(soft.resonance, 0.8);
  EXPECT_GT(soft.amplitude, 0.5) << "a swing, not the noise";
  EXPECT_NEAR(soft.dep, soft.resonance, 0.15 * soft.resonance) << "resonance " << soft.resonance;
  // a stiffer servo: a higher resonance, and DEP's swing follows it
  const Swing stiff = swing(10.0, 3.0);
  EXPECT_GT(stiff.resonance, soft.resonance * 1.15);
  EXPECT_NEAR(stiff.dep, stiff.resonance, 0.15 * stiff.resonance)
      << "resonance " << stiff.resonance;
  EXPECT_GT(stiff.dep, soft.dep * 1.1);

  // a frozen brain with nothing learned keeps it at rest
  Pendulum frozen;
  control::DepConfig cfg;
  cfg.learning = false;
  control::Dep still(1, 1, cfg);
  double rest = 0;
  frozen.frequency(still, 20.0, 10.0, false, &rest);
  EXPECT_LT(rest, 0.05);
}

}  // namespace

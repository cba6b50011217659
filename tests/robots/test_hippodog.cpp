// test_hippodog.cpp: the hippodog program's body, laid on its side or on its back, gets back
// onto its feet under a fresh homeokinetic brain, the program's coloured sensor noise (seeded)
// its only agitation.
#include <gtest/gtest.h>

#include <cstdint>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "../robots/rig.hpp"
#include "playful/robots/dog/dog.hpp"
#include "playful/robots/programs.hpp"
#include "playful/sim/app/setup.hpp"

using namespace playful;

namespace {

using Sets = std::vector<std::pair<std::string, std::string>>;

// feet of `robot` touching the ground
int feet_on_ground(const physics::Robot& robot) {
  int n = 0;
  for (const physics::Body* f : robot.feet()) n += (f->touching() & physics::category::ground) != 0;
  return n;
}

// the hippodog program (its world, body, brain and noise) for `seed` with the settings `sets`,
// not held at the start, laid over by `angle` (pi/2 its left side, -pi/2 its right, pi its
// back) with the sphere on the ground: seconds until it stands (trunk up axis above 0.7, the
// fall metric's stand threshold, and all four feet on the ground), or -1 when it does not
// within `limit`
double stand_up_time(std::uint64_t seed, double angle, double limit, const Sets& sets = {}) {
  const auto& info = sim::bundled_program("hippodog");
  sim::Program program(info.name, info.description, info.default_simtime);
  auto setup = info.make();
  setup->bind(program);
  program.bind_shared();
  program.params().set("experiment.hold_time", "0");
  for (const auto& [k, v] : sets) program.params().set(k, v);
  program.params().validate();
  sim::Assembly parts = setup->build(seed);
  auto& dog = dynamic_cast<physics::Dog&>(*parts.robot);
  physics::test::lay_over(dog, angle, dog.config().trunk_radius + 0.02);
  while (parts.experiment->time() < limit) {
    parts.experiment->step();
    if (dog.main_body().pose().rotation[8] > 0.7 && feet_on_ground(dog) == 4)
      return parts.experiment->time();
  }
  return -1;
}

}  // namespace

// measured (seconds to stand, seeds 1-8): from its side 134-264 (seeds 1-3: 135-246), from its
// back 2.1-8.7. The earlier body (dog.hip_abduction=false, dog.trunk_width=0.667,
// dog.sphere_lift=0.1) did not stand up from its side within 180 s in any of seeds 1-6, and
// from its back took 74 and 87 s in seeds 4 and 5
constexpr double kFromSide = 360;
constexpr double kFromBack = 20;

TEST(Hippodog, GetsUpFromEitherSideUnderAFreshBrain) {
  for (double angle : {std::numbers::pi / 2, -std::numbers::pi / 2})
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const double t = stand_up_time(seed, angle, kFromSide);
      EXPECT_GE(t, 0) << "seed " << seed << ", side " << (angle > 0 ? "left" : "right")
                      << ": not up within " << kFromSide << " s";
      RecordProperty((angle > 0 ? "left_s" : "right_s") + std::to_string(seed), std::to_string(t));
    }
}

TEST(Hippodog, GetsUpFromItsBackUnderAFreshBrain) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const double t = stand_up_time(seed, std::numbers::pi, kFromBack);
    EXPECT_GE(t, 0) << "seed " << seed << ": not up within " << kFromBack << " s";
    RecordProperty("back_s" + std::to_string(seed), std::to_string(t));
  }
}

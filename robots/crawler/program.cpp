// program.cpp: the crawler program: three capsules on two servos on a flat floor, the smallest
// body, with the configs' own defaults.
#include <memory>

#include "playful/physics/arena.hpp"
#include "playful/robots/crawler/crawler.hpp"
#include "playful/sim/app/setup.hpp"

namespace {

using namespace playful;

std::unique_ptr<playful::sim::ProgramSetup> crawler() {
  return std::make_unique<sim::BodySetup<physics::Crawler, physics::FlatFloor>>("crawler");
}

}  // namespace

PLAYFUL_PROGRAM(crawler,
                "three capsules on two servos on a flat floor, driven by the homeokinetic brain",
                "60s", crawler);

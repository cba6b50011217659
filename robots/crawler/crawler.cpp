// crawler.cpp: the crawler: three capsules on two servo hinges.
#include "playful/robots/crawler/crawler.hpp"

namespace playful::physics {

void CrawlerConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void CrawlerConfig::bind(ParamTable& table, const std::string& prefix) {
  table.real(prefix + ".radius", radius, Range::positive(1), "m", "capsule radius of each segment");
  table.real(prefix + ".length", length, Range::positive(5), "m",
             "straight length of each segment");
  // below a gram the servos' torque on the segments' tiny inertia is beyond what ODE integrates
  table.real(prefix + ".mass", mass, {0.001, 100}, "kg", "mass of each segment");
  table.real(prefix + ".range", range, Range::positive(2.5), "rad", "hinge servo range is +-range");
  table.real(prefix + ".power", power, Range::positive(1e4), "N m", "servo torque limit");
  table.real(prefix + ".damping", damping, {0, 100}, "N m s/rad", "servo viscous damping");
  table.choice(prefix + ".mode", mode, {{"velocity", ServoMode::velocity}, {"pid", ServoMode::pid}},
               "servo kind: joint motor (velocity) or direct torque (pid)");
}

Crawler::Crawler(World& world, const CrawlerConfig& config, Vec3 position, int group)
    : ServoRobot(world, "crawler", group), cfg_(config) {
  cfg_.validate();
  const double x = position[0];
  const double y = position[1];
  const double z = position[2] + cfg_.radius;

  // three capsules end to end along x (capsule axis z turned onto world x), resting on the ground
  const Mat3 along_x = {0, 0, 1, 0, 1, 0, -1, 0, 0};
  const double pitch = cfg_.length + 2 * cfg_.radius;
  Body* seg[3];
  for (int i = 0; i < 3; ++i) {
    BodySpec s;
    s.name = "crawler.segment" + std::to_string(i);
    s.geom.shape = Shape::capsule(cfg_.radius, cfg_.length);
    s.mass = cfg_.mass;
    s.pose = {{x + i * pitch, y, z}, along_x};
    s.geom.colour = {0.9f, 0.5f - 0.15f * static_cast<float>(i), 0.2f, 1.0f};
    seg[i] = &add_body(s);
  }

  // two hinges about the vertical at the touching ends, each with a servo
  ServoConfig sc;
  sc.min = -cfg_.range;
  sc.max = cfg_.range;
  sc.power = cfg_.power;
  sc.damping = cfg_.damping;
  sc.mode = cfg_.mode;
  for (int i = 0; i < 2; ++i) {
    const Vec3 anchor = {x + (i + 0.5) * pitch, y, z};
    Joint& j = add_hinge(*seg[i], seg[i + 1], anchor, {0, 0, 1});
    add_servo("crawler.hinge" + std::to_string(i), j, 0, sc);
  }
}

}  // namespace playful::physics

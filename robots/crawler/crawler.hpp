// crawler.hpp: the crawler, the smallest body: three capsules laid end to end on the ground,
// joined by two servo hinges about the vertical (a tiny planar snake).
#pragma once

#include <string>

#include "playful/params.hpp"
#include "playful/physics/robot.hpp"

namespace playful::physics {

/// Everything that describes the crawler. SI units. Defaults are the `crawler` program's body.
struct CrawlerConfig {
  /// capsule radius of each segment, m
  double radius = 0.1;
  /// straight length of each capsule (the caps add a radius at each end), m
  double length = 0.4;
  /// mass of each segment, kg (at least 0.001: lighter segments are beyond what ODE integrates)
  double mass = 0.2;
  /// each hinge's servo range is [-range, range] about straight, rad
  double range = 1.0;
  /// servo torque limit, N m
  double power = 1.0;
  /// servo viscous damping, N m s/rad
  double damping = 0.05;
  /// joint motor (velocity) or torque PID (pid)
  ServoMode mode = ServoMode::velocity;

  /// throws InputError naming the first bad member (its full key under `prefix`) and its value
  void validate(const std::string& prefix = "crawler") const;
  /// declares every member in `table` under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "crawler");
};

/// The crawler, named "crawler": three capsules "crawler.segment0" .. "crawler.segment2" lying
/// end to end along x, joined at their touching ends by two hinges about the vertical. Motors
/// and sensors: "crawler.hinge0", "crawler.hinge1" (the hinge angles). 2 DOF. Main body: the
/// first segment (at -x).
class Crawler : public ServoRobot {
 public:
  /// the configuration type (sim::BodySetup reads it)
  using Config = CrawlerConfig;
  /// builds the crawler lying on the ground along +x, its first segment's centre at
  /// (position.x, position.y) and its lowest point position.z above the ground (0: lying on it);
  /// validates `config` first (throws InputError)
  Crawler(World& world, const CrawlerConfig& config = {}, Vec3 position = {0, 0, 0}, int group = 1);
  /// the configuration it was built from
  const CrawlerConfig& config() const { return cfg_; }

 private:
  CrawlerConfig cfg_;
};

}  // namespace playful::physics

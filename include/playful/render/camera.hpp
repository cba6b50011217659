// camera.hpp: viewpoints (fixed, follow, top-down) and the view/projection maths the renderer uses.
#pragma once

#include "playful/math.hpp"
#include "playful/render/config.hpp"
#include "playful/scene.hpp"

namespace playful::render {

// the matrices here are playful::Mat4 (math.hpp): row-major, acting on column vectors; the
// renderer transposes them for GL

/// A view matrix: world to eye coordinates (x right, y up, looking along -z) for an eye at `eye`
/// looking at `target`, `up` roughly up.
Mat4 look_at(const Vec3& eye, const Vec3& target, const Vec3& up);

/// A perspective projection (GL clip space) with vertical field of view `fov_deg` (deg), aspect
/// width / height, and near and far clipping distances (m, 0 < near < far).
Mat4 perspective(double fov_deg, double aspect, double near_m, double far_m);

/// An orthographic projection (GL clip space) of the eye-space box [l, r] x [b, t] x [-n, -f].
Mat4 orthographic(double l, double r, double b, double t, double n, double f);

/// Where a camera is and where it looks.
struct CameraPose {
  Vec3 eye{0, -5, 2};    ///< camera position, m
  Vec3 target{0, 0, 0};  ///< point looked at (the image centre), m
  Vec3 up{0, 0, 1};      ///< the world direction that appears upwards in the image
};

/// A camera following its CameraConfig rule over the frames of one run.
class Camera {
 public:
  /// A camera with the given rule; throws InputError if the config is invalid.
  explicit Camera(const CameraConfig& config = {});

  /// Moves the camera for a frame of `scene` at simulated time `sim_time_s` (s) and returns its
  /// pose. The follow mode keeps the robot's shapes (group > 0) in view: it looks at the centre
  /// of their bounding box (scene.focus when there are none) and moves back along its line of
  /// sight when the box does not fit at `distance` and `height`. It smooths both with the elapsed
  /// simulated time; the first call after construction or reset(), and a call with an earlier
  /// time, jump straight to them.
  const CameraPose& update(const Scene& scene, double sim_time_s);

  /// The pose of the last update (or the initial one).
  const CameraPose& pose() const { return pose_; }

  /// Forgets the smoothing history: the next update jumps to its target.
  void reset() { primed_ = false; }

  /// The rule in use.
  const CameraConfig& config() const { return config_; }

  /// Replaces the rule (validated, throws InputError) and resets the smoothing.
  void set_config(const CameraConfig& config);

  /// The view matrix of the current pose.
  Mat4 view() const;

  /// The projection matrix for an image of aspect width / height.
  Mat4 projection(double aspect) const;

  /// Near clipping distance used by projection(), m.
  static constexpr double kNear = 0.05;
  /// Far clipping distance used by projection(), m.
  static constexpr double kFar = 500.0;

 private:
  CameraConfig config_;
  CameraPose pose_;
  Vec3 smoothed_focus_{0, 0, 0};
  double smoothed_scale_ = 1.0;  // how far back the follow camera is, times its configured offset
  double last_time_s_ = 0.0;
  bool primed_ = false;
};

}  // namespace playful::render

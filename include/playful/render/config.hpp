// config.hpp: the plain, defaulted, documented settings of the renderer and its camera.
#pragma once

#include <string>

#include "playful/params.hpp"
#include "playful/scene.hpp"

namespace playful::render {

/// Which offscreen GL implementation draws the frames.
enum class Backend {
  osmesa,  ///< Mesa's off-screen library (software, llvmpipe); the default, always built
  egl,     ///< EGL on Mesa's surfaceless platform with a pbuffer (built when PLAYFUL_HAVE_EGL)
};

/// The word naming a backend in the parameter table ("osmesa" or "egl").
std::string to_string(Backend backend);

/// Size and quality of the rendered frames.
struct RenderConfig {
  int width = 640;   ///< frame width, pixels
  int height = 480;  ///< frame height, pixels
  /// supersampling factor: draw at factor x size and box-filter down; 1 = off. Costs
  /// factor^2 in drawing time; msaa_samples is the cheaper anti-aliasing
  int antialias = 1;
  /// GL multisamples per pixel: smooths edges so thin legs stay smooth and visible in
  /// wide views; 0 or 1 = off (the default: on llvmpipe 4 samples about double the frame time);
  /// more than the GL offers (llvmpipe: 4) is reduced to its maximum
  int msaa_samples = 0;
  bool shadows = true;         ///< cast shadows from a shadow map of the sun light
  int shadow_map_size = 1024;  ///< side of the square shadow depth map, texels
  /// half side of the square ground region around the camera target that receives shadows, m;
  /// smaller gives sharper shadows
  double shadow_extent = 8.0;
  /// compass angle of the sun from +x towards +y, deg
  double light_azimuth_deg = -30.0;
  double light_elevation_deg = 60.0;  ///< height of the sun above the horizon, deg
  double tile_size = 1.0;             ///< side of one ground checker tile, m
  /// distance from the camera at which the ground fades fully into the sky colour, m
  double fog_distance = 60.0;
  Backend backend = Backend::osmesa;  ///< offscreen GL implementation

  /// Throws InputError naming the first bad member (its full key under `prefix`) and its value.
  void validate(const std::string& prefix = "render") const;
  /// Declares every member in `table` as "<prefix>.<member>" (e.g. "render.width").
  void bind(ParamTable& table, const std::string& prefix = "render");
};

/// How the camera chooses its viewpoint.
enum class CameraMode {
  fixed,   ///< stays at `eye` looking at `target`
  follow,  ///< keeps the scene's focus in view from `distance`, `height`, `azimuth_deg`, smoothed
  top,     ///< looks straight down on `target` from `top_height` (whole arenas)
};

/// Where the camera looks from.
struct CameraConfig {
  CameraMode mode = CameraMode::follow;  ///< viewpoint rule
  Vec3 eye{4.0, -6.0, 3.0};              ///< fixed mode: camera position, m
  Vec3 target{0.0, 0.0, 0.3};            ///< fixed and top modes: point looked at, m
  double distance = 3.5;                 ///< follow mode: horizontal distance from the focus, m
  double height = 1.8;                   ///< follow mode: eye height above the focus, m
  /// follow mode: compass angle of the eye seen from the focus, from +x towards +y, deg
  double azimuth_deg = -60.0;
  /// follow mode: time constant of the exponential smoothing of the focus, s of simulated time;
  /// 0 = no smoothing
  double smoothing_s = 0.5;
  double top_height = 22.0;  ///< top mode: eye height above `target`, m
  double fov_deg = 45.0;     ///< vertical field of view, deg

  /// Throws InputError naming the first bad member (its full key under `prefix`) and its value.
  void validate(const std::string& prefix = "camera") const;
  /// Declares every member in `table` as "<prefix>.<member>" (vectors as ".x", ".y", ".z").
  void bind(ParamTable& table, const std::string& prefix = "camera");
};

}  // namespace playful::render

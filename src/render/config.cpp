// config.cpp: validation and parameter binding of RenderConfig and CameraConfig.
#include "playful/render/config.hpp"

#include <cmath>

namespace playful::render {

std::string to_string(Backend backend) { return backend == Backend::egl ? "egl" : "osmesa"; }

void RenderConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void RenderConfig::bind(ParamTable& t, const std::string& p) {
  t.integer(p + ".width", width, {16, 4096}, "pixel", "frame width");
  t.integer(p + ".height", height, {16, 4096}, "pixel", "frame height");
  t.integer(p + ".antialias", antialias, {1, 4}, "-",
            "supersampling factor: draw at factor x size, box-filter down; 1 = off");
  t.integer(p + ".msaa_samples", msaa_samples, {0, 16}, "-",
            "GL multisamples per pixel (edge anti-aliasing); 0 = off, reduced to the GL's maximum");
  t.flag(p + ".shadows", shadows, "cast shadows (shadow map of the sun)");
  t.integer(p + ".shadow_map_size", shadow_map_size, {256, 8192}, "texel",
            "side of the square shadow depth map");
  t.real(p + ".shadow_extent", shadow_extent, {1, 100}, "m",
         "half side of the region around the camera target that receives shadows");
  t.real(p + ".light_azimuth_deg", light_azimuth_deg, {-360, 360}, "deg",
         "compass angle of the sun, from +x towards +y");
  t.real(p + ".light_elevation_deg", light_elevation_deg, {10, 90}, "deg",
         "height of the sun above the horizon");
  t.real(p + ".tile_size", tile_size, {0.01, 100}, "m", "side of one ground checker tile");
  t.real(p + ".fog_distance", fog_distance, {1, 10000}, "m",
         "distance at which the ground fades fully into the sky");
  t.choice(p + ".backend", backend, {{"osmesa", Backend::osmesa}, {"egl", Backend::egl}},
           "offscreen GL implementation (egl = EGL surfaceless, if built)");
  // the supersampled drawing must fit the largest framebuffer
  t.check([this, p] {
    if (width * antialias > 8192 || height * antialias > 8192)
      throw InputError(p + ".antialias: " + std::to_string(antialias) + " with a " +
                       std::to_string(width) + "x" + std::to_string(height) +
                       " frame exceeds the 8192 pixel drawing limit");
  });
}

void CameraConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void CameraConfig::bind(ParamTable& t, const std::string& p) {
  t.choice(p + ".mode", mode,
           {{"fixed", CameraMode::fixed}, {"follow", CameraMode::follow}, {"top", CameraMode::top}},
           "viewpoint rule: fixed eye/target, follow the robot, or top-down");
  const char* axes[3] = {".x", ".y", ".z"};
  for (int i = 0; i < 3; ++i)
    t.real(p + ".eye" + axes[i], eye[i], {-1000, 1000}, "m", "fixed mode: camera position");
  for (int i = 0; i < 3; ++i)
    t.real(p + ".target" + axes[i], target[i], {-1000, 1000}, "m",
           "fixed and top modes: point looked at");
  t.real(p + ".distance", distance, {0.1, 1000}, "m",
         "follow mode: horizontal distance to the focus");
  t.real(p + ".height", height, {-100, 1000}, "m", "follow mode: eye height above the focus");
  t.real(p + ".azimuth_deg", azimuth_deg, {-360, 360}, "deg",
         "follow mode: compass angle of the eye seen from the focus, from +x towards +y");
  t.real(p + ".smoothing_s", smoothing_s, {0, 100}, "s",
         "follow mode: time constant of the focus smoothing (simulated time); 0 = none");
  t.real(p + ".top_height", top_height, {0.5, 10000}, "m", "top mode: eye height above the target");
  t.real(p + ".fov_deg", fov_deg, {5, 150}, "deg", "vertical field of view");
  // a fixed camera needs a direction to look in
  t.check([this, p] {
    if (mode == CameraMode::fixed && norm(sub(eye, target)) < 1e-6)
      throw InputError(p + ".eye equals " + p + ".target: the view has no direction");
  });
}

}  // namespace playful::render

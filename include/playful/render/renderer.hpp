// renderer.hpp: draws a Scene offscreen into an RGB image: lit shapes, a checkered ground, shadows.
#pragma once

#include <memory>
#include <string>

#include "playful/render/camera.hpp"
#include "playful/render/config.hpp"
#include "playful/render/image.hpp"
#include "playful/scene.hpp"

namespace playful::render {

/// Draws scenes with one offscreen GL context. Meshes and shaders are built once at construction.
/// Not copyable; use from one thread at a time.
class Renderer {
 public:
  /// Validates both configs (InputError) and starts the GL backend (std::runtime_error on failure).
  explicit Renderer(const RenderConfig& config = {}, const CameraConfig& camera = {});
  /// Releases the GL objects and the context.
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Moves the camera for simulated time `sim_time_s` (s) and draws `scene`. The image is
  /// config().width x config().height, top row first, and stays valid until the next call.
  const Image& render(const Scene& scene, double sim_time_s);

  /// The camera (its pose after the last render, its config).
  Camera& camera();
  /// The settings in use.
  const RenderConfig& config() const;
  /// The GL renderer string of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& gl_renderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One frame of `scene` with a fresh renderer (the camera jumps straight to its target): for users'
/// own programs and quick looks. Slow for many frames; keep a Renderer for those.
Image snapshot(const Scene& scene, const CameraConfig& camera = {},
               const RenderConfig& config = {});

}  // namespace playful::render

// renderer.hpp: draws a Scene offscreen into an RGB image: lit shapes, a checkered ground, shadows.
#pragma once

#include <memory>
#include <string>

#include "playful/render/camera.hpp"
#include "playful/render/config.hpp"
#include "playful/render/image.hpp"
#include "playful/render/overlay.hpp"
#include "playful/scene.hpp"

namespace playful::render {

/// Draws scenes with one offscreen GL context. Meshes and shaders are built once at construction.
/// With a panel width the frame grows by that many columns on the right, where the brain panel
/// (overlay.hpp) is drawn; the 3-D view keeps config.width x config.height pixels.
/// Not copyable; use from one thread at a time.
class Renderer {
 public:
  /// Validates both configs (InputError) and starts the GL backend (std::runtime_error on failure).
  /// `panel_width` (pixels, 0: none) is the brain panel's width beside the view; InputError when
  /// negative or when the whole frame exceeds the 8192 pixel drawing limit.
  explicit Renderer(const RenderConfig& config = {}, const CameraConfig& camera = {},
                    int panel_width = 0);
  /// Releases the GL objects and the context.
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Moves the camera for simulated time `sim_time_s` (s) and draws `scene`. The image is
  /// config().width x config().height, top row first, and stays valid until the next call.
  const Image& render(const Scene& scene, double sim_time_s);

  /// The same, with the brain panel showing `overlay` to the right of the view. The image is
  /// (config().width + panel_width()) x config().height. Throws std::logic_error when the
  /// renderer was made without a panel. A plain render() of a renderer with a panel draws it
  /// empty.
  const Image& render(const Scene& scene, double sim_time_s, const OverlayData& overlay);

  /// The panel's width, pixels (0: none).
  int panel_width() const;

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

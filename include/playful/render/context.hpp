// context.hpp: an offscreen GL context behind a small interface, made by OSMesa or EGL surfaceless.
// No X display is needed by either.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "playful/render/config.hpp"

namespace playful::render {

/// An offscreen OpenGL (compatibility profile) context with its own colour + depth framebuffer of a
/// fixed size. Owns its C handles; not copyable.
class Context {
 public:
  Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  /// Releases the context and its framebuffer.
  virtual ~Context() = default;

  /// Makes this context current on the calling thread, its framebuffer the default one.
  virtual void make_current() = 0;

  /// The address of a GL function ("glClear", ...) for this context, or nullptr if unknown.
  virtual void* proc_address(const char* name) = 0;

  /// Finishes drawing and returns the framebuffer as RGBA bytes, bottom row first (GL's order),
  /// width() * height() * 4 bytes, valid until the next call or destruction.
  virtual std::span<const std::uint8_t> read_pixels() = 0;

  /// Framebuffer width, pixels.
  virtual int width() const = 0;
  /// Framebuffer height, pixels.
  virtual int height() const = 0;
  /// The backend that made this context.
  virtual Backend backend() const = 0;
};

/// True when this build contains the EGL backend (compiled with PLAYFUL_HAVE_EGL).
bool egl_available_in_build();

/// Makes an offscreen context of width x height pixels with the chosen backend. Throws
/// std::runtime_error with the reason when the backend is missing from the build or cannot start.
std::unique_ptr<Context> make_context(Backend backend, int width, int height);

}  // namespace playful::render

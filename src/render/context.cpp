// context.cpp: the backend choice and the GL function table.
#include <stdexcept>

#include "gl_api.hpp"

namespace playful::render {

bool egl_available_in_build() {
#ifdef PLAYFUL_HAVE_EGL
  return true;
#else
  return false;
#endif
}

std::unique_ptr<Context> make_context(Backend backend, int width, int height) {
  if (width <= 0 || height <= 0)
    throw std::runtime_error("render context: bad size " + std::to_string(width) + "x" +
                             std::to_string(height));
  switch (backend) {
    case Backend::osmesa:
      return detail::make_osmesa_context(width, height);
    case Backend::egl:
#ifdef PLAYFUL_HAVE_EGL
      return detail::make_egl_context(width, height);
#else
      throw std::runtime_error(
          "render.backend=egl: this build has no EGL backend (configure with libegl-dev and "
          "PLAYFUL_WITH_EGL=ON), use render.backend=osmesa");
#endif
  }
  throw std::runtime_error("render context: unknown backend");
}

namespace detail {

void GlApi::load(Context& context) {
  // look each name up; a missing one means the GL is too old (needs 2.1 + framebuffer objects)
#define PLAYFUL_GL_LOAD(type, name)                                                    \
  name = reinterpret_cast<type>(context.proc_address("gl" #name));                     \
  if (!name)                                                                           \
    throw std::runtime_error("render: the GL of the " + to_string(context.backend()) + \
                             " backend lacks gl" #name                                 \
                             " (needs OpenGL 2.1 + framebuffer objects)");
  PLAYFUL_GL_FUNCTIONS(PLAYFUL_GL_LOAD)
#undef PLAYFUL_GL_LOAD
}

}  // namespace detail
}  // namespace playful::render

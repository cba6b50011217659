// egl_context.cpp: the EGL backend: Mesa's surfaceless platform (no X, no GPU needed), desktop GL,
// drawing into a pbuffer surface.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "gl_api.hpp"
#include "library.hpp"

namespace playful::render::detail {

namespace {

// the EGL functions used, X(name) for egl<name>: called as egl().name(...), loaded from the library
// the first time a context is made
#define PLAYFUL_EGL_FUNCTIONS(X) \
  X(BindAPI)                     \
  X(ChooseConfig)                \
  X(CreateContext)               \
  X(CreatePbufferSurface)        \
  X(DestroyContext)              \
  X(DestroySurface)              \
  X(GetCurrentContext)           \
  X(GetError)                    \
  X(GetProcAddress)              \
  X(Initialize)                  \
  X(MakeCurrent)                 \
  X(QueryString)                 \
  X(Terminate)

struct EglApi {
#define PLAYFUL_EGL_MEMBER(name) decltype(&egl##name) name = nullptr;
  PLAYFUL_EGL_FUNCTIONS(PLAYFUL_EGL_MEMBER)
#undef PLAYFUL_EGL_MEMBER
};

const EglApi& egl() {
  static const EglApi api = [] {
    const std::string what = "EGL";
    void* lib = open_library({"libEGL.so.1", "libEGL.so"}, what);
    EglApi a;
#define PLAYFUL_EGL_LOAD(name) load_function(a.name, lib, "egl" #name, what);
    PLAYFUL_EGL_FUNCTIONS(PLAYFUL_EGL_LOAD)
#undef PLAYFUL_EGL_LOAD
    return a;
  }();
  return api;
}

std::string egl_error_name(EGLint e) {
  switch (e) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    default: {
      char buf[16];
      std::snprintf(buf, sizeof buf, "0x%04x", static_cast<unsigned>(e));
      return buf;
    }
  }
}

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("EGL surfaceless backend unavailable: " + what + " (" +
                           egl_error_name(egl().GetError()) + "); use render.backend=osmesa");
}

// the surfaceless display, initialised once per process while any context uses it: eglTerminate
// would pull it from under other contexts, so it is reference-counted here
class SurfacelessDisplay {
 public:
  static std::shared_ptr<SurfacelessDisplay> get() {
    static std::mutex mutex;
    static std::weak_ptr<SurfacelessDisplay> shared;
    std::lock_guard lock(mutex);
    auto d = shared.lock();
    if (!d) {
      d = std::shared_ptr<SurfacelessDisplay>(new SurfacelessDisplay());
      shared = d;
    }
    return d;
  }
  ~SurfacelessDisplay() { egl().Terminate(display_); }
  SurfacelessDisplay(const SurfacelessDisplay&) = delete;
  SurfacelessDisplay& operator=(const SurfacelessDisplay&) = delete;
  EGLDisplay handle() const { return display_; }

 private:
  SurfacelessDisplay() {
    // the platform extension must be offered by the client library
    const char* client = egl().QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!client || std::string(client).find("EGL_MESA_platform_surfaceless") == std::string::npos)
      fail("the EGL library offers no EGL_MESA_platform_surfaceless");
    auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        egl().GetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_display) fail("no eglGetPlatformDisplayEXT");
    display_ = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) fail("no surfaceless display");
    EGLint major = 0;
    EGLint minor = 0;
    if (!egl().Initialize(display_, &major, &minor)) fail("eglInitialize failed");
  }
  EGLDisplay display_ = EGL_NO_DISPLAY;
};

class EglContext final : public Context {
 public:
  EglContext(int width, int height) : width_(width), height_(height) {
    display_ = SurfacelessDisplay::get();
    EGLDisplay d = display_->handle();
    // desktop OpenGL, an RGBA8 + depth24 pbuffer config
    if (!egl().BindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API) failed");
    const EGLint config_attributes[] = {EGL_SURFACE_TYPE,
                                        EGL_PBUFFER_BIT,
                                        EGL_RED_SIZE,
                                        8,
                                        EGL_GREEN_SIZE,
                                        8,
                                        EGL_BLUE_SIZE,
                                        8,
                                        EGL_ALPHA_SIZE,
                                        8,
                                        EGL_DEPTH_SIZE,
                                        24,
                                        EGL_RENDERABLE_TYPE,
                                        EGL_OPENGL_BIT,
                                        EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!egl().ChooseConfig(d, config_attributes, &config, 1, &count) || count < 1)
      fail("no RGBA8/depth24 pbuffer config for desktop OpenGL");
    const EGLint surface_attributes[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
    surface_ = egl().CreatePbufferSurface(d, config, surface_attributes);
    if (surface_ == EGL_NO_SURFACE) fail("eglCreatePbufferSurface failed");
    context_ = egl().CreateContext(d, config, EGL_NO_CONTEXT, nullptr);
    if (context_ == EGL_NO_CONTEXT) {
      egl().DestroySurface(d, surface_);
      fail("eglCreateContext failed");
    }
    try {
      make_current();
      read_ = reinterpret_cast<decltype(&glReadPixels)>(proc_address("glReadPixels"));
      pixel_store_ = reinterpret_cast<decltype(&glPixelStorei)>(proc_address("glPixelStorei"));
      if (!read_ || !pixel_store_) fail("no glReadPixels through eglGetProcAddress");
    } catch (...) {
      release();
      throw;
    }
    pixels_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  }

  ~EglContext() override { release(); }

  void make_current() override {
    if (current_context == this) return;
    if (!egl().MakeCurrent(display_->handle(), surface_, surface_, context_))
      fail("eglMakeCurrent failed");
    current_context = this;
  }

  void* proc_address(const char* name) override {
    return reinterpret_cast<void*>(egl().GetProcAddress(name));
  }

  std::span<const std::uint8_t> read_pixels() override {
    pixel_store_(GL_PACK_ALIGNMENT, 1);
    read_(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, pixels_.data());
    return {pixels_.data(), pixels_.size()};
  }

  int width() const override { return width_; }
  int height() const override { return height_; }
  Backend backend() const override { return Backend::egl; }

 private:
  void release() {
    if (current_context == this) current_context = nullptr;
    EGLDisplay d = display_->handle();
    if (egl().GetCurrentContext() == context_)
      egl().MakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    egl().DestroyContext(d, context_);
    egl().DestroySurface(d, surface_);
  }

  int width_;
  int height_;
  std::shared_ptr<SurfacelessDisplay> display_;
  EGLSurface surface_ = EGL_NO_SURFACE;
  EGLContext context_ = EGL_NO_CONTEXT;
  decltype(&glReadPixels) read_ = nullptr;
  decltype(&glPixelStorei) pixel_store_ = nullptr;
  std::vector<std::uint8_t> pixels_;
};

}  // namespace

std::unique_ptr<Context> make_egl_context(int width, int height) {
  return std::make_unique<EglContext>(width, height);
}

}  // namespace playful::render::detail

// osmesa_context.cpp: the OSMesa backend: a software GL context drawing into our own RGBA buffer.
#include <GL/osmesa.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "gl_api.hpp"
#include "library.hpp"

namespace playful::render::detail {

namespace {

// the OSMesa functions used, X(name) for OSMesa<name>: called as osmesa().name(...), loaded from
// the library the first time a context is made
#define PLAYFUL_OSMESA_FUNCTIONS(X) \
  X(CreateContextAttribs)           \
  X(CreateContextExt)               \
  X(MakeCurrent)                    \
  X(DestroyContext)                 \
  X(GetProcAddress)

struct OsmesaApi {
#define PLAYFUL_OSMESA_MEMBER(name) decltype(&OSMesa##name) name = nullptr;
  PLAYFUL_OSMESA_FUNCTIONS(PLAYFUL_OSMESA_MEMBER)
#undef PLAYFUL_OSMESA_MEMBER
};

const OsmesaApi& osmesa() {
  static const OsmesaApi api = [] {
    const std::string what = "OSMesa";
    void* lib = open_library({"libOSMesa.so.8", "libOSMesa.so"}, what);
    OsmesaApi a;
#define PLAYFUL_OSMESA_LOAD(name) load_function(a.name, lib, "OSMesa" #name, what);
    PLAYFUL_OSMESA_FUNCTIONS(PLAYFUL_OSMESA_LOAD)
#undef PLAYFUL_OSMESA_LOAD
    return a;
  }();
  return api;
}

struct OsmesaDeleter {
  void operator()(osmesa_context* c) const { osmesa().DestroyContext(c); }
};

class OsmesaContext final : public Context {
 public:
  OsmesaContext(int width, int height)
      : width_(width),
        height_(height),
        buffer_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
    // a compatibility-profile context with a 24-bit depth buffer, RGBA bytes
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_COMPAT_PROFILE,
                              0};
    context_.reset(osmesa().CreateContextAttribs(attributes, nullptr));
    if (!context_) context_.reset(osmesa().CreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr));
    if (!context_) throw std::runtime_error("OSMesa: cannot create a context");
    bind();
  }

  ~OsmesaContext() override {
    // unbind first: a later context must not be mistaken for this one by make_current
    if (current_context == this) {
      osmesa().MakeCurrent(nullptr, nullptr, 0, 0, 0);
      current_context = nullptr;
    }
  }

  void make_current() override {
    if (current_context != this) bind();
  }

  void* proc_address(const char* name) override {
    return reinterpret_cast<void*>(osmesa().GetProcAddress(name));
  }

  std::span<const std::uint8_t> read_pixels() override {
    // the framebuffer is our buffer, bottom row first (OSMESA_Y_UP default): finish and hand it out
    if (!finish_) finish_ = reinterpret_cast<decltype(&glFinish)>(proc_address("glFinish"));
    finish_();
    return {buffer_.data(), buffer_.size()};
  }

  int width() const override { return width_; }
  int height() const override { return height_; }
  Backend backend() const override { return Backend::osmesa; }

 private:
  void bind() {
    if (!osmesa().MakeCurrent(context_.get(), buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
      throw std::runtime_error("OSMesa: cannot make the context current (" +
                               std::to_string(width_) + "x" + std::to_string(height_) + ")");
    current_context = this;
  }

  int width_;
  int height_;
  std::vector<std::uint8_t> buffer_;
  std::unique_ptr<osmesa_context, OsmesaDeleter> context_;
  decltype(&glFinish) finish_ = nullptr;
};

}  // namespace

std::unique_ptr<Context> make_osmesa_context(int width, int height) {
  return std::make_unique<OsmesaContext>(width, height);
}

}  // namespace playful::render::detail

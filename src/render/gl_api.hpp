// gl_api.hpp (private): the GL functions the renderer calls, loaded through the context's
// proc-address function. Calling through this table (never the linked gl* symbols) keeps the OSMesa
// and EGL backends apart even when both libraries are in the process.
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <memory>
#include <string>

#include "playful/render/context.hpp"

namespace playful::render::detail {

// X(type, name): one GL function, called as gl.name(...), looked up as "gl" #name
#define PLAYFUL_GL_FUNCTIONS(X)                                              \
  X(decltype(&glClear), Clear)                                               \
  X(decltype(&glClearColor), ClearColor)                                     \
  X(decltype(&glClearDepth), ClearDepth)                                     \
  X(decltype(&glEnable), Enable)                                             \
  X(decltype(&glDisable), Disable)                                           \
  X(decltype(&glViewport), Viewport)                                         \
  X(decltype(&glDepthFunc), DepthFunc)                                       \
  X(decltype(&glCullFace), CullFace)                                         \
  X(decltype(&glPolygonOffset), PolygonOffset)                               \
  X(decltype(&glColorMask), ColorMask)                                       \
  X(decltype(&glDepthMask), DepthMask)                                       \
  X(decltype(&glBlendFunc), BlendFunc)                                       \
  X(decltype(&glReadPixels), ReadPixels)                                     \
  X(decltype(&glPixelStorei), PixelStorei)                                   \
  X(decltype(&glFinish), Finish)                                             \
  X(decltype(&glGetString), GetString)                                       \
  X(decltype(&glGetError), GetError)                                         \
  X(decltype(&glGetIntegerv), GetIntegerv)                                   \
  X(decltype(&glDrawElements), DrawElements)                                 \
  X(decltype(&glDrawArrays), DrawArrays)                                     \
  X(decltype(&glLineWidth), LineWidth)                                       \
  X(decltype(&glBindTexture), BindTexture)                                   \
  X(decltype(&glGenTextures), GenTextures)                                   \
  X(decltype(&glDeleteTextures), DeleteTextures)                             \
  X(decltype(&glTexImage2D), TexImage2D)                                     \
  X(decltype(&glTexParameteri), TexParameteri)                               \
  X(decltype(&glTexParameterfv), TexParameterfv)                             \
  X(decltype(&glDrawBuffer), DrawBuffer)                                     \
  X(decltype(&glReadBuffer), ReadBuffer)                                     \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                   \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                         \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                         \
  X(PFNGLBUFFERDATAPROC, BufferData)                                         \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                   \
  X(PFNGLCREATESHADERPROC, CreateShader)                                     \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                     \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                   \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                       \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                             \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                     \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                   \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                     \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)                         \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                       \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                     \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                           \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                         \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                   \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                         \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                           \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                           \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                           \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                           \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                                           \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)                             \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                             \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)               \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                       \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                               \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                               \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)                     \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                 \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                         \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                             \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                             \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)               \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                               \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)

// the table itself: every member non-null after load()
struct GlApi {
#define PLAYFUL_GL_MEMBER(type, name) type name = nullptr;
  PLAYFUL_GL_FUNCTIONS(PLAYFUL_GL_MEMBER)
#undef PLAYFUL_GL_MEMBER

  // looks every function up in `context` (current); throws std::runtime_error naming a missing one
  void load(Context& context);
};

// the context this thread last made current through a backend (both backends share the GL
// dispatch, so each checks this rather than its own library's idea of "current")
inline thread_local const Context* current_context = nullptr;

// the backend factories behind make_context
std::unique_ptr<Context> make_osmesa_context(int width, int height);
#ifdef PLAYFUL_HAVE_EGL
std::unique_ptr<Context> make_egl_context(int width, int height);
#endif

}  // namespace playful::render::detail

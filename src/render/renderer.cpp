// renderer.cpp: draws a Scene with GLSL 1.20 shaders (compatibility GL 2.1 + framebuffer objects):
// lit shapes from pre-built unit meshes (levels of detail), a procedurally checkered ground, shadow
// mapping from a sun light, anti-aliasing by GL multisampling and/or supersampling (draw at k x
// size, box-filter down on the CPU). The unit meshes are built in meshes.cpp, the GLSL programs in
// shaders.cpp, and every lighting constant comes from the table in lighting.hpp.
#include "playful/render/renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "gl_api.hpp"
#include "lighting.hpp"
#include "meshes.hpp"
#include "panel.hpp"
#include "shaders.hpp"

namespace playful::render {

namespace {

// depth of the sun's view volume around the ground point looked at, m
constexpr double kShadowDepthRange = 120.0;

// uniform locations of one program
struct Uniforms {
  GLint view_proj = -1, light_matrix = -1, rot = -1, pos = -1, scale = -1, stretch = -1;
  GLint colour = -1, shadows = -1, light_dir = -1, eye = -1, fog = -1;
  GLint inv_tile = -1, sun = -1, shadow_map = -1, shadow_bias = -1;
};

// a row-major matrix (math.hpp) as the column-major floats GL wants: the one place the render
// layer transposes
template <std::size_t S>
std::array<float, S> gl_floats(const std::array<double, S>& m) {
  const std::array<double, S> t = transpose(m);
  std::array<float, S> f{};
  for (std::size_t i = 0; i < S; ++i) f[i] = static_cast<float>(t[i]);
  return f;
}

}  // namespace

struct Renderer::Impl {
  RenderConfig config;
  Camera camera;
  std::unique_ptr<Context> context;
  detail::GlApi gl;
  std::string renderer_name;
  GLuint shape_program = 0;
  GLuint ground_program = 0;
  GLuint depth_program = 0;
  GLuint panel_program = 0;
  Uniforms shape;
  Uniforms ground;
  Uniforms depth;
  Uniforms panel_uniforms;
  int panel = 0;  // the brain panel's width, output pixels (0: none)
  GLuint panel_buffer = 0;
  detail::PanelGeometry panel_geometry;
  GLuint vertex_buffer = 0;
  GLuint index_buffer = 0;
  double focal_pixels = 1.0;
  GLuint shadow_texture = 0;
  GLuint shadow_framebuffer = 0;
  GLuint msaa_framebuffer = 0;
  GLuint msaa_buffers[2] = {0, 0};
  int samples = 0;
  detail::Meshes meshes;
  Image image;
  std::vector<std::uint32_t> row_sums;
  std::vector<const SceneShape*> translucent;

  Impl(const RenderConfig& c, const CameraConfig& cam, int panel_width)
      : config(c), camera(cam), panel(panel_width) {
    config.validate();
    // the panel widens the frame on the right; the whole drawing must fit the framebuffer limit
    if (panel < 0) throw InputError("render: panel width " + std::to_string(panel) + " < 0");
    if ((config.width + panel) * config.antialias > 8192)
      throw InputError("render: a " + std::to_string(config.width) + "-pixel view and a " +
                       std::to_string(panel) + "-pixel panel at antialias " +
                       std::to_string(config.antialias) + " exceed the 8192 pixel drawing limit");
    context = make_context(config.backend, (config.width + panel) * config.antialias,
                           config.height * config.antialias);
    context->make_current();
    gl.load(*context);
    renderer_name = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
    try {
      setup();
    } catch (...) {
      release();
      throw;
    }
    image.resize(config.width + panel, config.height);
  }

  ~Impl() { release(); }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void release() {
    if (!context) return;
    context->make_current();
    if (shadow_framebuffer) gl.DeleteFramebuffers(1, &shadow_framebuffer);
    if (msaa_framebuffer) gl.DeleteFramebuffers(1, &msaa_framebuffer);
    if (msaa_buffers[0]) gl.DeleteRenderbuffers(2, msaa_buffers);
    msaa_framebuffer = msaa_buffers[0] = msaa_buffers[1] = 0;
    if (shadow_texture) gl.DeleteTextures(1, &shadow_texture);
    if (vertex_buffer) gl.DeleteBuffers(1, &vertex_buffer);
    if (index_buffer) gl.DeleteBuffers(1, &index_buffer);
    if (shape_program) gl.DeleteProgram(shape_program);
    if (ground_program) gl.DeleteProgram(ground_program);
    if (depth_program) gl.DeleteProgram(depth_program);
    if (panel_program) gl.DeleteProgram(panel_program);
    if (panel_buffer) gl.DeleteBuffers(1, &panel_buffer);
    shadow_framebuffer = shadow_texture = vertex_buffer = index_buffer = panel_buffer = 0;
    shape_program = ground_program = depth_program = panel_program = 0;
  }

  // builds a program and looks up its uniforms (-1 for those it does not use)
  GLuint link(const detail::ProgramSource& source, Uniforms& u) {
    GLuint p = detail::build_program(gl, source);
    auto at = [&](const char* name) { return gl.GetUniformLocation(p, name); };
    u = {at("u_view_proj"), at("u_light_matrix"), at("u_rot"),        at("u_pos"),
         at("u_scale"),     at("u_stretch"),      at("u_colour"),     at("u_shadows"),
         at("u_light_dir"), at("u_eye"),          at("u_fog"),        at("u_inv_tile"),
         at("u_sun"),       at("u_shadow_map"),   at("u_shadow_bias")};
    return p;
  }

  void setup() {
    shape_program = link(detail::kShapeProgram, shape);
    ground_program = link(detail::kGroundProgram, ground);
    depth_program = link(detail::kDepthProgram, depth);
    if (panel > 0) {
      panel_program = link(detail::kPanelProgram, panel_uniforms);
      gl.GenBuffers(1, &panel_buffer);
    }
    // the meshes go to the GL once
    gl.GenBuffers(1, &vertex_buffer);
    gl.BindBuffer(GL_ARRAY_BUFFER, vertex_buffer);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(meshes.vertices.size() * sizeof(float)),
                  meshes.vertices.data(), GL_STATIC_DRAW);
    gl.GenBuffers(1, &index_buffer);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(meshes.indices.size() * sizeof(GLushort)),
                  meshes.indices.data(), GL_STATIC_DRAW);
    gl.EnableVertexAttribArray(detail::kPosition);
    gl.EnableVertexAttribArray(detail::kNormal);
    mesh_attributes();
    // the shadow map: a depth texture compared in the shader, drawn through its own framebuffer
    if (config.shadows) {
      gl.GenTextures(1, &shadow_texture);
      gl.ActiveTexture(GL_TEXTURE0);
      gl.BindTexture(GL_TEXTURE_2D, shadow_texture);
      gl.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, config.shadow_map_size,
                    config.shadow_map_size, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      // outside the map the border depth 1 means lit
      const float border[4] = {1, 1, 1, 1};
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
      gl.TexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
      gl.GenFramebuffers(1, &shadow_framebuffer);
      gl.BindFramebuffer(GL_FRAMEBUFFER, shadow_framebuffer);
      gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_texture,
                              0);
      gl.DrawBuffer(GL_NONE);
      gl.ReadBuffer(GL_NONE);
      GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
      gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
      if (status != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("render: the shadow-map framebuffer is incomplete (status " +
                                 std::to_string(status) + "); run with render.shadows=false");
    }
    // multisampled anti-aliasing: draw into a multisample framebuffer, resolve into the context's
    GLint max_samples = 0;
    gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
    samples = std::min(config.msaa_samples, static_cast<int>(max_samples));
    if (samples >= 2) {
      gl.GenRenderbuffers(2, msaa_buffers);
      gl.BindRenderbuffer(GL_RENDERBUFFER, msaa_buffers[0]);
      gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, context->width(),
                                        context->height());
      gl.BindRenderbuffer(GL_RENDERBUFFER, msaa_buffers[1]);
      gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24,
                                        context->width(), context->height());
      gl.BindRenderbuffer(GL_RENDERBUFFER, 0);
      gl.GenFramebuffers(1, &msaa_framebuffer);
      gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_framebuffer);
      gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                 msaa_buffers[0]);
      gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                 msaa_buffers[1]);
      GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
      gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
      if (status != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("render: the multisample framebuffer is incomplete (status " +
                                 std::to_string(status) + "); run with render.msaa_samples=0");
    } else {
      samples = 0;
    }
    // constant uniforms: fog ramp on the squared distance, the sun, and the ground's sun term
    // (it faces up: the sun's strength times its height), all from the lighting table
    const detail::Lighting& lighting = detail::kLighting;
    float fog_start = static_cast<float>(lighting.fog_start * config.fog_distance);
    float fog_end = static_cast<float>(config.fog_distance);
    float fog_scale = 1.0f / (fog_end * fog_end - fog_start * fog_start);
    Vec3 l = light_direction();
    float sun = lighting.sun_strength * static_cast<float>(l[2]);
    for (GLuint program : {shape_program, ground_program}) {
      const Uniforms& u = program == shape_program ? shape : ground;
      gl.UseProgram(program);
      gl.Uniform1i(u.shadow_map, 0);
      gl.Uniform1i(u.shadows, config.shadows ? 1 : 0);
      gl.Uniform2f(u.fog, fog_start * fog_start, fog_scale);
    }
    gl.UseProgram(shape_program);
    gl.Uniform3f(shape.light_dir, static_cast<float>(l[0]), static_cast<float>(l[1]),
                 static_cast<float>(l[2]));
    gl.UseProgram(ground_program);
    gl.Uniform1f(ground.inv_tile, static_cast<float>(1.0 / config.tile_size));
    const detail::Rgb& tint = lighting.sun_tint;
    gl.Uniform3f(ground.sun, tint.r * sun, tint.g * sun, tint.b * sun);
    gl.UseProgram(0);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LEQUAL);
    gl.CullFace(GL_BACK);
    gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    GLenum e = gl.GetError();
    if (e != GL_NO_ERROR)
      throw std::runtime_error("render: GL error " + std::to_string(e) + " while setting up");
  }

  // the attributes read the unit meshes' vertex buffer
  void mesh_attributes() {
    constexpr GLsizei stride = detail::Meshes::kFloats * sizeof(float);
    gl.BindBuffer(GL_ARRAY_BUFFER, vertex_buffer);
    gl.VertexAttribPointer(detail::kPosition, 4, GL_FLOAT, GL_FALSE, stride, nullptr);
    gl.VertexAttribPointer(detail::kNormal, 3, GL_FLOAT, GL_FALSE, stride,
                           reinterpret_cast<const void*>(4 * sizeof(float)));
  }

  // the brain panel right of the view: its triangles, then its lines (as wide as a pixel of the
  // output), flat, over whatever the view's clear left there; the mesh attributes restored after
  void draw_panel(const OverlayData& data, int view_w, int h) {
    const int k = config.antialias;
    panel_geometry.build(panel, config.height, data);
    gl.Viewport(view_w, 0, panel * k, h);
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_CULL_FACE);
    gl.UseProgram(panel_program);
    gl.Uniform3f(panel_uniforms.scale, 2.0f / static_cast<float>(panel),
                 2.0f / static_cast<float>(config.height), 1.0f);
    gl.BindBuffer(GL_ARRAY_BUFFER, panel_buffer);
    constexpr GLsizei stride = detail::kPanelFloats * sizeof(float);
    auto draw = [&](std::span<const float> v, GLenum mode) {
      if (v.empty()) return;
      gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size_bytes()), v.data(),
                    GL_STREAM_DRAW);
      gl.VertexAttribPointer(detail::kPosition, 2, GL_FLOAT, GL_FALSE, stride, nullptr);
      gl.VertexAttribPointer(detail::kNormal, 3, GL_FLOAT, GL_FALSE, stride,
                             reinterpret_cast<const void*>(2 * sizeof(float)));
      gl.DrawArrays(mode, 0, static_cast<GLsizei>(v.size() / detail::kPanelFloats));
    };
    draw(panel_geometry.triangles(), GL_TRIANGLES);
    gl.LineWidth(static_cast<float>(k));
    draw(panel_geometry.lines(), GL_LINES);
    gl.LineWidth(1.0f);
    mesh_attributes();
    gl.Enable(GL_DEPTH_TEST);
    gl.UseProgram(0);
  }

  // unit vector towards the sun
  Vec3 light_direction() const {
    double az = config.light_azimuth_deg * std::numbers::pi / 180;
    double el = config.light_elevation_deg * std::numbers::pi / 180;
    return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  }

  // the sun's view-projection around the ground point below `centre`, snapped to whole texels so
  // shadows do not shimmer while the camera follows
  Mat4 light_view_projection(const Vec3& centre, double e) const {
    Vec3 l = light_direction();
    constexpr double kDistance = 100.0;
    Vec3 up = std::abs(l[2]) > 0.99 ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
    Mat4 view = look_at(scale(l, kDistance), {0, 0, 0}, up);
    const Vec3 c = transform_point(view, {centre[0], centre[1], 0});
    double texel = 2 * e / config.shadow_map_size;
    double cx = std::round(c[0] / texel) * texel;
    double cy = std::round(c[1] / texel) * texel;
    double centre_depth = -c[2];
    Mat4 projection =
        orthographic(cx - e, cx + e, cy - e, cy + e, centre_depth - kShadowDepthRange / 2,
                     centre_depth + kShadowDepthRange / 2);
    return multiply(projection, view);
  }

  // how one shape is drawn: which unit mesh, its scale and stretch
  struct Part {
    detail::Range range;
    float scale[3];
    float stretch;
  };

  Part part_of(const SceneShape& s, int level) const {
    auto positive = [](double v) { return static_cast<float>(std::max(v, 1e-6)); };
    const detail::RoundMeshes& round = meshes.levels[level];
    float r = positive(s.size[0]);
    float len = std::max(0.0f, static_cast<float>(s.size[1]));
    switch (s.kind) {
      case ShapeKind::box:
        return {meshes.box, {positive(s.size[0]), positive(s.size[1]), positive(s.size[2])}, 0};
      case ShapeKind::sphere:
        return {round.sphere, {r, r, r}, 0};
      case ShapeKind::capsule:
        return {round.capsule, {r, r, r}, len};
      case ShapeKind::cylinder:
        return {round.cylinder, {r, r, r}, len};
      case ShapeKind::plane:
        return {meshes.quad, {2 * positive(s.size[0]), 2 * positive(s.size[1]), 1}, 0};
    }
    return {};
  }

  // the level of detail for the shape's radius as seen from the eye
  int level_of(const SceneShape& s, const Vec3& eye) const {
    double d2 = 0;
    for (int i = 0; i < 3; ++i) d2 += (s.pose.position[i] - eye[i]) * (s.pose.position[i] - eye[i]);
    double pixels = s.size[0] * focal_pixels / std::max(std::sqrt(d2), Camera::kNear);
    int level = 0;
    while (level < detail::kLevels - 1 && pixels >= detail::kDetails[level].below_pixels) ++level;
    return level;
  }

  static bool finite_pose(const SceneShape& s) {
    for (double v : s.pose.position)
      if (!std::isfinite(v)) return false;
    for (double v : s.pose.rotation)
      if (!std::isfinite(v)) return false;
    for (double v : s.size)
      if (!std::isfinite(v)) return false;
    return true;
  }

  void draw_shape(const SceneShape& s, const Uniforms& u, bool with_colour, const Vec3& eye) {
    if (!finite_pose(s)) return;
    Part part = part_of(s, level_of(s, eye));
    const auto rot = gl_floats(s.pose.rotation);
    gl.UniformMatrix3fv(u.rot, 1, GL_FALSE, rot.data());
    gl.Uniform3f(u.pos, static_cast<float>(s.pose.position[0]),
                 static_cast<float>(s.pose.position[1]), static_cast<float>(s.pose.position[2]));
    gl.Uniform3f(u.scale, part.scale[0], part.scale[1], part.scale[2]);
    gl.Uniform1f(u.stretch, part.stretch);
    if (with_colour) gl.Uniform4f(u.colour, s.colour.r, s.colour.g, s.colour.b, s.colour.a);
    // planes are seen, and cast shadows, from both sides
    bool two_sided = s.kind == ShapeKind::plane;
    if (two_sided) gl.Disable(GL_CULL_FACE);
    gl.DrawElements(GL_TRIANGLES, part.range.count, GL_UNSIGNED_SHORT,
                    reinterpret_cast<const void*>(static_cast<std::size_t>(part.range.first) *
                                                  sizeof(GLushort)));
    if (two_sided) gl.Enable(GL_CULL_FACE);
  }

  void shadow_pass(const Scene& scene, const Mat4& light_vp, const Vec3& eye) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, shadow_framebuffer);
    gl.Viewport(0, 0, config.shadow_map_size, config.shadow_map_size);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    gl.UseProgram(depth_program);
    const auto m = gl_floats(light_vp);
    gl.UniformMatrix4fv(depth.view_proj, 1, GL_FALSE, m.data());
    // front faces into the map (thin walls keep a solid shadow), pushed away by their slope
    gl.Enable(GL_CULL_FACE);
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(2.0f, 4.0f);
    for (const auto& s : scene.shapes)
      if (s.colour.a > 0.5f) draw_shape(s, depth, false, eye);
    gl.Disable(GL_POLYGON_OFFSET_FILL);
  }

  const Image& render(const Scene& scene, double sim_time_s, const OverlayData* overlay) {
    context->make_current();
    const CameraPose& pose = camera.update(scene, sim_time_s);
    // pixels per metre at unit distance, for choosing mesh detail
    focal_pixels =
        0.5 * context->height() / std::tan(camera.config().fov_deg * std::numbers::pi / 360);
    Vec3 ground_centre{pose.target[0], pose.target[1], 0};
    // shadows cover the configured region, or all the ground a top-down view sees
    double extent = config.shadow_extent;
    if (camera.config().mode == CameraMode::top) {
      double half_height =
          camera.config().top_height * std::tan(camera.config().fov_deg * std::numbers::pi / 360);
      double aspect = static_cast<double>(config.width) / config.height;
      extent = std::max(extent, 1.05 * half_height * std::max(aspect, 1.0));
    }
    Mat4 light_vp = light_view_projection(ground_centre, extent);
    // receivers compare a texel and a half nearer the sun: no acne where shapes touch the ground
    auto bias_depth =
        static_cast<float>(1.5 * 2 * extent / config.shadow_map_size / kShadowDepthRange);
    // pass 1: depth from the sun
    if (config.shadows) shadow_pass(scene, light_vp, pose.eye);
    // pass 2: the view, sky first (over the whole framebuffer; the view's part is w wide)
    int w = config.width * config.antialias;
    int h = context->height();
    gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_framebuffer);
    gl.Viewport(0, 0, w, h);
    const detail::Rgb& sky = detail::kLighting.sky;
    gl.ClearColor(sky.r, sky.g, sky.b, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.UseProgram(shape_program);
    if (config.shadows) {
      gl.ActiveTexture(GL_TEXTURE0);
      gl.BindTexture(GL_TEXTURE_2D, shadow_texture);
    }
    Mat4 view_proj = multiply(camera.projection(static_cast<double>(w) / h), camera.view());
    const auto vp = gl_floats(view_proj);
    // shadow-map coordinates: the sun's clip space [-1, 1]^3 taken to the texture's [0, 1]^3
    const Mat4 bias = scale_translate({0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
    const auto lm = gl_floats(multiply(bias, light_vp));
    for (GLuint program : {ground_program, shape_program}) {
      const Uniforms& u = program == shape_program ? shape : ground;
      gl.UseProgram(program);
      gl.UniformMatrix4fv(u.view_proj, 1, GL_FALSE, vp.data());
      gl.UniformMatrix4fv(u.light_matrix, 1, GL_FALSE, lm.data());
      gl.Uniform3f(u.eye, static_cast<float>(pose.eye[0]), static_cast<float>(pose.eye[1]),
                   static_cast<float>(pose.eye[2]));
      gl.Uniform1f(u.shadow_bias, bias_depth);
    }
    gl.Enable(GL_CULL_FACE);
    // opaque shapes, then the ground (hidden parts fail the depth test early), then translucent
    // ones
    translucent.clear();
    for (const auto& s : scene.shapes) {
      if (s.colour.a >= 0.999f)
        draw_shape(s, shape, true, pose.eye);
      else if (s.colour.a > 0.0f)
        translucent.push_back(&s);
    }
    if (scene.has_ground) draw_ground(pose);
    if (!translucent.empty()) {
      gl.UseProgram(shape_program);
      gl.Enable(GL_BLEND);
      gl.DepthMask(GL_FALSE);
      for (const SceneShape* s : translucent) draw_shape(*s, shape, true, pose.eye);
      gl.DepthMask(GL_TRUE);
      gl.Disable(GL_BLEND);
    }
    gl.UseProgram(0);
    if (panel > 0) {
      static const OverlayData empty;
      draw_panel(overlay ? *overlay : empty, w, h);
    }
    // resolve the samples into the context's framebuffer, then read and filter it
    const int full_w = context->width();
    if (msaa_framebuffer) {
      gl.BindFramebuffer(GL_READ_FRAMEBUFFER, msaa_framebuffer);
      gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
      gl.BlitFramebuffer(0, 0, full_w, h, 0, 0, full_w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
      gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    }
    downsample(context->read_pixels(), full_w);
    return image;
  }

  void draw_ground(const CameraPose& pose) {
    // a square around the point looked at, reaching past the fog distance
    double half =
        std::max(1.5 * config.fog_distance, std::abs(pose.eye[2]) * 4.0 + config.fog_distance);
    gl.UseProgram(ground_program);
    const auto rot = gl_floats(kIdentity3);
    gl.UniformMatrix3fv(ground.rot, 1, GL_FALSE, rot.data());
    gl.Uniform3f(ground.pos, static_cast<float>(pose.target[0]), static_cast<float>(pose.target[1]),
                 0);
    gl.Uniform3f(ground.scale, static_cast<float>(2 * half), static_cast<float>(2 * half), 1);
    gl.Uniform1f(ground.stretch, 0);
    gl.Disable(GL_CULL_FACE);
    gl.DrawElements(GL_TRIANGLES, meshes.quad.count, GL_UNSIGNED_SHORT,
                    reinterpret_cast<const void*>(static_cast<std::size_t>(meshes.quad.first) *
                                                  sizeof(GLushort)));
    gl.Enable(GL_CULL_FACE);
  }

  // box filter k x k blocks of the RGBA framebuffer (bottom row first) into the RGB image (top
  // first)
  void downsample(std::span<const std::uint8_t> rgba, int w) {
    const int k = config.antialias;
    const int out_w = image.width;
    const int out_h = image.height;
    if (k == 1) {
      for (int y = 0; y < out_h; ++y) {
        const std::uint8_t* src = rgba.data() + static_cast<std::size_t>(out_h - 1 - y) * w * 4;
        std::uint8_t* dst = image.pixel(0, y);
        for (int x = 0; x < out_w; ++x) {
          dst[3 * x] = src[4 * x];
          dst[3 * x + 1] = src[4 * x + 1];
          dst[3 * x + 2] = src[4 * x + 2];
        }
      }
      return;
    }
    row_sums.resize(static_cast<std::size_t>(out_w) * 3);
    const std::uint32_t area = static_cast<std::uint32_t>(k * k);
    for (int y = 0; y < out_h; ++y) {
      std::fill(row_sums.begin(), row_sums.end(), 0u);
      // the k source rows of output row y (GL row 0 is the bottom)
      for (int dy = 0; dy < k; ++dy) {
        int src_row = (out_h - 1 - y) * k + dy;
        const std::uint8_t* src = rgba.data() + static_cast<std::size_t>(src_row) * w * 4;
        for (int x = 0; x < out_w; ++x) {
          std::uint32_t* sum = row_sums.data() + 3 * x;
          for (int dx = 0; dx < k; ++dx) {
            const std::uint8_t* p = src + 4 * (x * k + dx);
            sum[0] += p[0];
            sum[1] += p[1];
            sum[2] += p[2];
          }
        }
      }
      std::uint8_t* dst = image.pixel(0, y);
      for (int i = 0; i < out_w * 3; ++i)
        dst[i] =
            static_cast<std::uint8_t>((row_sums[static_cast<std::size_t>(i)] + area / 2) / area);
    }
  }
};

Renderer::Renderer(const RenderConfig& config, const CameraConfig& camera, int panel_width)
    : impl_(std::make_unique<Impl>(config, camera, panel_width)) {}

Renderer::~Renderer() = default;

const Image& Renderer::render(const Scene& scene, double sim_time_s) {
  return impl_->render(scene, sim_time_s, nullptr);
}

const Image& Renderer::render(const Scene& scene, double sim_time_s, const OverlayData& overlay) {
  if (impl_->panel == 0)
    throw std::logic_error("Renderer::render: an overlay needs a renderer made with a panel width");
  return impl_->render(scene, sim_time_s, &overlay);
}

int Renderer::panel_width() const { return impl_->panel; }

Camera& Renderer::camera() { return impl_->camera; }

const RenderConfig& Renderer::config() const { return impl_->config; }

const std::string& Renderer::gl_renderer() const { return impl_->renderer_name; }

Image snapshot(const Scene& scene, const CameraConfig& camera, const RenderConfig& config) {
  Renderer renderer(config, camera);
  return renderer.render(scene, 0.0);
}

}  // namespace playful::render

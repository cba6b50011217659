// renderer.cpp: draws a Scene with GLSL 1.20 shaders (compatibility GL 2.1 + framebuffer objects):
// lit shapes from pre-built unit meshes, a procedurally checkered ground, shadow mapping from a sun
// light, supersampled anti-aliasing (draw at k x size, box-filter down on the CPU).
#include "playful/render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "gl_api.hpp"

namespace playful::render {

namespace {

// tessellation of the unit meshes: modest, llvmpipe is a software rasteriser
constexpr int kSlices = 20;  // around the z axis
constexpr int kStacks = 12;  // pole to pole, even so that the sphere splits into two hemispheres

// the sky (clear and fog) colour, linear 0..1
constexpr float kSky[3] = {0.70f, 0.79f, 0.88f};

// attribute locations shared by both programs
constexpr GLuint kPosition = 0;
constexpr GLuint kNormal = 1;

const char* const kShapeVertex = R"(#version 120
attribute vec3 a_pos;
attribute vec3 a_normal;
uniform mat4 u_view_proj;
uniform mat4 u_light_matrix;
uniform mat3 u_rot;
uniform vec3 u_pos;
uniform vec3 u_scale;
uniform vec3 u_offset;
varying vec3 v_world;
varying vec3 v_normal;
varying vec4 v_shadow;
void main() {
  vec3 world = u_rot * (a_pos * u_scale + u_offset) + u_pos;
  v_world = world;
  v_normal = u_rot * (a_normal / u_scale);
  v_shadow = u_light_matrix * vec4(world, 1.0);
  gl_Position = u_view_proj * vec4(world, 1.0);
}
)";

const char* const kShapeFragment = R"(#version 120
uniform vec4 u_colour;
uniform int u_shadows;
uniform vec3 u_light_dir;
uniform vec3 u_eye;
uniform vec3 u_sky;
uniform vec2 u_fog;
uniform sampler2DShadow u_shadow_map;
varying vec3 v_world;
varying vec3 v_normal;
varying vec4 v_shadow;
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 to_eye = u_eye - v_world;
  // sun (diffuse + specular, shadowed) and a sky/ground hemisphere ambient
  float diffuse = max(dot(n, u_light_dir), 0.0);
  float lit = 1.0;
  if (u_shadows == 1 && diffuse > 0.0) lit = shadow2D(u_shadow_map, v_shadow.xyz).r;
  vec3 ambient = mix(vec3(0.20, 0.19, 0.17), vec3(0.36, 0.40, 0.46), 0.5 + 0.5 * n.z);
  vec3 h = normalize(u_light_dir + normalize(to_eye));
  float spec = 0.25 * lit * pow(max(dot(n, h), 0.0), 40.0);
  vec3 c = u_colour.rgb * (ambient + (0.72 * diffuse * lit) * vec3(1.0, 0.97, 0.92)) + vec3(spec);
  // distance fog into the sky colour, ramped on the squared distance
  float fog = clamp((dot(to_eye, to_eye) - u_fog.x) * u_fog.y, 0.0, 1.0);
  gl_FragColor = vec4(mix(c, u_sky, fog), u_colour.a);
}
)";

const char* const kGroundFragment = R"(#version 120
uniform int u_shadows;
uniform vec3 u_eye;
uniform vec3 u_sky;
uniform vec2 u_fog;
uniform float u_inv_tile;
uniform vec3 u_sun;
uniform vec3 u_ambient;
uniform sampler2DShadow u_shadow_map;
varying vec3 v_world;
varying vec4 v_shadow;
void main() {
  // box-filtered checker tiles (no shimmering in the distance): 0 or 1 per tile, grey far away
  vec2 p = v_world.xy * u_inv_tile;
  vec2 w = abs(dFdx(p)) + abs(dFdy(p)) + 0.001;
  vec2 i = 2.0 * (abs(fract((p - 0.5 * w) * 0.5) - 0.5) - abs(fract((p + 0.5 * w) * 0.5) - 0.5)) / w;
  vec3 base = mix(vec3(0.66, 0.67, 0.63), vec3(0.44, 0.47, 0.45), 0.5 - 0.5 * i.x * i.y);
  // the ground faces up: its sun and ambient light are constants
  float lit = 1.0;
  if (u_shadows == 1) lit = shadow2D(u_shadow_map, v_shadow.xyz).r;
  vec3 c = base * (u_ambient + lit * u_sun);
  vec3 to_eye = u_eye - v_world;
  float fog = clamp((dot(to_eye, to_eye) - u_fog.x) * u_fog.y, 0.0, 1.0);
  gl_FragColor = vec4(mix(c, u_sky, fog), 1.0);
}
)";

const char* const kDepthVertex = R"(#version 120
attribute vec3 a_pos;
uniform mat4 u_view_proj;
uniform mat3 u_rot;
uniform vec3 u_pos;
uniform vec3 u_scale;
uniform vec3 u_offset;
void main() {
  gl_Position = u_view_proj * vec4(u_rot * (a_pos * u_scale + u_offset) + u_pos, 1.0);
}
)";

const char* const kDepthFragment = R"(#version 120
void main() { gl_FragColor = vec4(1.0); }
)";

// a contiguous run of vertices in the mesh buffer
struct Range {
  GLint first = 0;
  GLsizei count = 0;
};

// all unit meshes, interleaved position + normal, triangles
struct Meshes {
  std::vector<float> data;
  Range box, sphere, upper_hemisphere, lower_hemisphere, tube, caps, quad;

  void vertex(float x, float y, float z, float nx, float ny, float nz) {
    data.insert(data.end(), {x, y, z, nx, ny, nz});
  }
  GLint size() const { return static_cast<GLint>(data.size() / 6); }
  Range since(GLint first) const { return {first, size() - first}; }

  Meshes() {
    // unit cube [-0.5, 0.5]^3, one normal per face, counter-clockwise seen from outside
    GLint first = size();
    for (int axis = 0; axis < 3; ++axis)
      for (int sign = -1; sign <= 1; sign += 2) {
        float n[3] = {0, 0, 0};
        n[axis] = static_cast<float>(sign);
        int u = (axis + 1) % 3;
        int w = (axis + 2) % 3;
        float corners[4][2] = {{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.5f, 0.5f}, {-0.5f, 0.5f}};
        int order[6] = {0, 1, 2, 0, 2, 3};
        for (int k : order) {
          float p[3];
          p[axis] = 0.5f * static_cast<float>(sign);
          // flip one tangent on the negative side to keep the winding outward
          p[u] = corners[k][0] * static_cast<float>(sign);
          p[w] = corners[k][1];
          vertex(p[0], p[1], p[2], n[0], n[1], n[2]);
        }
      }
    box = since(first);
    // unit sphere, stacks from the north pole down: the first half is the upper hemisphere
    first = size();
    auto sphere_point = [](int i, int j, float* p) {
      double phi = std::numbers::pi * i / kStacks;
      double theta = 2 * std::numbers::pi * j / kSlices;
      p[0] = static_cast<float>(std::sin(phi) * std::cos(theta));
      p[1] = static_cast<float>(std::sin(phi) * std::sin(theta));
      p[2] = static_cast<float>(std::cos(phi));
    };
    for (int i = 0; i < kStacks; ++i) {
      if (i == kStacks / 2) upper_hemisphere = since(first);
      for (int j = 0; j < kSlices; ++j) {
        float a[3], b[3], c[3], d[3];
        sphere_point(i, j, a);
        sphere_point(i + 1, j, b);
        sphere_point(i + 1, j + 1, c);
        sphere_point(i, j + 1, d);
        for (const float* p : {a, b, c, a, c, d}) vertex(p[0], p[1], p[2], p[0], p[1], p[2]);
      }
    }
    sphere = since(first);
    lower_hemisphere = {upper_hemisphere.first + upper_hemisphere.count,
                        sphere.count - upper_hemisphere.count};
    // unit-radius tube along z from -0.5 to 0.5, smooth normals
    first = size();
    for (int j = 0; j < kSlices; ++j) {
      double t0 = 2 * std::numbers::pi * j / kSlices;
      double t1 = 2 * std::numbers::pi * (j + 1) / kSlices;
      float x0 = static_cast<float>(std::cos(t0)), y0 = static_cast<float>(std::sin(t0));
      float x1 = static_cast<float>(std::cos(t1)), y1 = static_cast<float>(std::sin(t1));
      vertex(x0, y0, -0.5f, x0, y0, 0);
      vertex(x1, y1, -0.5f, x1, y1, 0);
      vertex(x1, y1, 0.5f, x1, y1, 0);
      vertex(x0, y0, -0.5f, x0, y0, 0);
      vertex(x1, y1, 0.5f, x1, y1, 0);
      vertex(x0, y0, 0.5f, x0, y0, 0);
    }
    tube = since(first);
    // the two end discs of the tube
    first = size();
    for (int j = 0; j < kSlices; ++j) {
      double t0 = 2 * std::numbers::pi * j / kSlices;
      double t1 = 2 * std::numbers::pi * (j + 1) / kSlices;
      float x0 = static_cast<float>(std::cos(t0)), y0 = static_cast<float>(std::sin(t0));
      float x1 = static_cast<float>(std::cos(t1)), y1 = static_cast<float>(std::sin(t1));
      vertex(0, 0, 0.5f, 0, 0, 1);
      vertex(x0, y0, 0.5f, 0, 0, 1);
      vertex(x1, y1, 0.5f, 0, 0, 1);
      vertex(0, 0, -0.5f, 0, 0, -1);
      vertex(x1, y1, -0.5f, 0, 0, -1);
      vertex(x0, y0, -0.5f, 0, 0, -1);
    }
    caps = since(first);
    // unit square in the xy plane, facing +z
    first = size();
    vertex(-0.5f, -0.5f, 0, 0, 0, 1);
    vertex(0.5f, -0.5f, 0, 0, 0, 1);
    vertex(0.5f, 0.5f, 0, 0, 0, 1);
    vertex(-0.5f, -0.5f, 0, 0, 0, 1);
    vertex(0.5f, 0.5f, 0, 0, 0, 1);
    vertex(-0.5f, 0.5f, 0, 0, 0, 1);
    quad = since(first);
  }
};

// uniform locations of one program
struct Uniforms {
  GLint view_proj = -1, light_matrix = -1, rot = -1, pos = -1, scale = -1, offset = -1;
  GLint colour = -1, shadows = -1, light_dir = -1, eye = -1, sky = -1, fog = -1;
  GLint inv_tile = -1, sun = -1, ambient = -1, shadow_map = -1;
};

// column-major double matrix to GL floats
std::array<float, 16> to_float(const Mat4& m) {
  std::array<float, 16> f{};
  for (int i = 0; i < 16; ++i) f[static_cast<std::size_t>(i)] = static_cast<float>(m[static_cast<std::size_t>(i)]);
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
  Uniforms shape;
  Uniforms ground;
  Uniforms depth;
  GLuint vertex_buffer = 0;
  GLuint shadow_texture = 0;
  GLuint shadow_framebuffer = 0;
  Meshes meshes;
  Image image;
  std::vector<std::uint32_t> row_sums;
  std::vector<const SceneShape*> translucent;

  Impl(const RenderConfig& c, const CameraConfig& cam) : config(c), camera(cam) {
    config.validate();
    context = make_context(config.backend, config.width * config.antialias,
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
    image.resize(config.width, config.height);
  }

  ~Impl() { release(); }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void release() {
    if (!context) return;
    context->make_current();
    if (shadow_framebuffer) gl.DeleteFramebuffers(1, &shadow_framebuffer);
    if (shadow_texture) gl.DeleteTextures(1, &shadow_texture);
    if (vertex_buffer) gl.DeleteBuffers(1, &vertex_buffer);
    if (shape_program) gl.DeleteProgram(shape_program);
    if (ground_program) gl.DeleteProgram(ground_program);
    if (depth_program) gl.DeleteProgram(depth_program);
    shadow_framebuffer = shadow_texture = vertex_buffer = 0;
    shape_program = ground_program = depth_program = 0;
  }

  GLuint compile(GLenum type, const char* source) {
    GLuint s = gl.CreateShader(type);
    gl.ShaderSource(s, 1, &source, nullptr);
    gl.CompileShader(s);
    GLint ok = 0;
    gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
      gl.DeleteShader(s);
      throw std::runtime_error(std::string("render: shader does not compile: ") + log);
    }
    return s;
  }

  GLuint link(const char* vertex_source, const char* fragment_source, Uniforms& u) {
    GLuint vs = compile(GL_VERTEX_SHADER, vertex_source);
    GLuint fs = 0;
    try {
      fs = compile(GL_FRAGMENT_SHADER, fragment_source);
    } catch (...) {
      gl.DeleteShader(vs);
      throw;
    }
    GLuint p = gl.CreateProgram();
    gl.AttachShader(p, vs);
    gl.AttachShader(p, fs);
    gl.BindAttribLocation(p, kPosition, "a_pos");
    gl.BindAttribLocation(p, kNormal, "a_normal");
    gl.LinkProgram(p);
    gl.DeleteShader(vs);
    gl.DeleteShader(fs);
    GLint ok = 0;
    gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl.GetProgramInfoLog(p, sizeof log, nullptr, log);
      gl.DeleteProgram(p);
      throw std::runtime_error(std::string("render: shaders do not link: ") + log);
    }
    auto at = [&](const char* name) { return gl.GetUniformLocation(p, name); };
    u = {at("u_view_proj"), at("u_light_matrix"), at("u_rot"),      at("u_pos"),
         at("u_scale"),     at("u_offset"),       at("u_colour"),   at("u_shadows"),
         at("u_light_dir"), at("u_eye"),          at("u_sky"),      at("u_fog"),
         at("u_inv_tile"),  at("u_sun"),          at("u_ambient"),  at("u_shadow_map")};
    return p;
  }

  void setup() {
    shape_program = link(kShapeVertex, kShapeFragment, shape);
    ground_program = link(kShapeVertex, kGroundFragment, ground);
    depth_program = link(kDepthVertex, kDepthFragment, depth);
    // the meshes go to the GL once
    gl.GenBuffers(1, &vertex_buffer);
    gl.BindBuffer(GL_ARRAY_BUFFER, vertex_buffer);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(meshes.data.size() * sizeof(float)),
                  meshes.data.data(), GL_STATIC_DRAW);
    gl.EnableVertexAttribArray(kPosition);
    gl.EnableVertexAttribArray(kNormal);
    gl.VertexAttribPointer(kPosition, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    gl.VertexAttribPointer(kNormal, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                           reinterpret_cast<const void*>(3 * sizeof(float)));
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
      gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_texture, 0);
      gl.DrawBuffer(GL_NONE);
      gl.ReadBuffer(GL_NONE);
      GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
      gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
      if (status != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("render: the shadow-map framebuffer is incomplete (status " +
                                 std::to_string(status) + "); run with render.shadows=false");
    }
    // constant uniforms: fog ramp on the squared distance, the sun, the ground's fixed lighting
    float fog_start = static_cast<float>(0.3 * config.fog_distance);
    float fog_end = static_cast<float>(config.fog_distance);
    float fog_scale = 1.0f / (fog_end * fog_end - fog_start * fog_start);
    Vec3 l = light_direction();
    float sun = 0.72f * static_cast<float>(l[2]);
    for (GLuint program : {shape_program, ground_program}) {
      const Uniforms& u = program == shape_program ? shape : ground;
      gl.UseProgram(program);
      gl.Uniform1i(u.shadow_map, 0);
      gl.Uniform1i(u.shadows, config.shadows ? 1 : 0);
      gl.Uniform3f(u.sky, kSky[0], kSky[1], kSky[2]);
      gl.Uniform2f(u.fog, fog_start * fog_start, fog_scale);
    }
    gl.UseProgram(shape_program);
    gl.Uniform3f(shape.light_dir, static_cast<float>(l[0]), static_cast<float>(l[1]),
                 static_cast<float>(l[2]));
    gl.UseProgram(ground_program);
    gl.Uniform1f(ground.inv_tile, static_cast<float>(1.0 / config.tile_size));
    gl.Uniform3f(ground.sun, sun, 0.97f * sun, 0.92f * sun);
    gl.Uniform3f(ground.ambient, 0.36f, 0.40f, 0.46f);
    gl.UseProgram(0);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LEQUAL);
    gl.CullFace(GL_BACK);
    gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    GLenum e = gl.GetError();
    if (e != GL_NO_ERROR)
      throw std::runtime_error("render: GL error " + std::to_string(e) + " while setting up");
  }

  // unit vector towards the sun
  Vec3 light_direction() const {
    double az = config.light_azimuth_deg * std::numbers::pi / 180;
    double el = config.light_elevation_deg * std::numbers::pi / 180;
    return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  }

  // the sun's view-projection around the ground point below `centre`, snapped to whole texels so
  // shadows do not shimmer while the camera follows
  Mat4 light_view_projection(const Vec3& centre) const {
    Vec3 l = light_direction();
    constexpr double kDistance = 100.0;
    Vec3 up = std::abs(l[2]) > 0.99 ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
    Mat4 view = look_at({l[0] * kDistance, l[1] * kDistance, l[2] * kDistance}, {0, 0, 0}, up);
    double c[3];
    for (int r = 0; r < 3; ++r)
      c[r] = view[static_cast<std::size_t>(r)] * centre[0] + view[static_cast<std::size_t>(4 + r)] * centre[1] +
             view[static_cast<std::size_t>(12 + r)];
    double e = config.shadow_extent;
    double texel = 2 * e / config.shadow_map_size;
    double cx = std::round(c[0] / texel) * texel;
    double cy = std::round(c[1] / texel) * texel;
    double centre_depth = -c[2];
    Mat4 projection = orthographic(cx - e, cx + e, cy - e, cy + e, centre_depth - 60, centre_depth + 60);
    return multiply(projection, view);
  }

  // how one shape is drawn: scale and offset of the unit mesh, and which meshes
  struct Part {
    Range range;
    float scale[3];
    float offset[3];
  };

  int parts_of(const SceneShape& s, Part* parts) const {
    auto positive = [](double v) { return static_cast<float>(std::max(v, 1e-6)); };
    float r = positive(s.size[0]);
    float len = positive(s.size[1]);
    switch (s.kind) {
      case ShapeKind::box:
        parts[0] = {meshes.box, {positive(s.size[0]), positive(s.size[1]), positive(s.size[2])}, {0, 0, 0}};
        return 1;
      case ShapeKind::sphere:
        parts[0] = {meshes.sphere, {r, r, r}, {0, 0, 0}};
        return 1;
      case ShapeKind::capsule:
        parts[0] = {meshes.tube, {r, r, len}, {0, 0, 0}};
        parts[1] = {meshes.upper_hemisphere, {r, r, r}, {0, 0, 0.5f * len}};
        parts[2] = {meshes.lower_hemisphere, {r, r, r}, {0, 0, -0.5f * len}};
        return 3;
      case ShapeKind::cylinder:
        parts[0] = {meshes.tube, {r, r, len}, {0, 0, 0}};
        parts[1] = {meshes.caps, {r, r, len}, {0, 0, 0}};
        return 2;
      case ShapeKind::plane:
        parts[0] = {meshes.quad, {2 * positive(s.size[0]), 2 * positive(s.size[1]), 1}, {0, 0, 0}};
        return 1;
    }
    return 0;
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

  void draw_shape(const SceneShape& s, const Uniforms& u, bool with_colour) {
    if (!finite_pose(s)) return;
    Part parts[3];
    int n = parts_of(s, parts);
    float rot[9];
    for (int i = 0; i < 9; ++i) rot[i] = static_cast<float>(s.pose.rotation[static_cast<std::size_t>(i)]);
    // the scene's rotation is row-major: let GL transpose it
    gl.UniformMatrix3fv(u.rot, 1, GL_TRUE, rot);
    gl.Uniform3f(u.pos, static_cast<float>(s.pose.position[0]), static_cast<float>(s.pose.position[1]),
                 static_cast<float>(s.pose.position[2]));
    if (with_colour) gl.Uniform4f(u.colour, s.colour.r, s.colour.g, s.colour.b, s.colour.a);
    bool two_sided = s.kind == ShapeKind::plane;
    if (two_sided) gl.Disable(GL_CULL_FACE);
    for (int i = 0; i < n; ++i) {
      gl.Uniform3f(u.scale, parts[i].scale[0], parts[i].scale[1], parts[i].scale[2]);
      gl.Uniform3f(u.offset, parts[i].offset[0], parts[i].offset[1], parts[i].offset[2]);
      gl.DrawArrays(GL_TRIANGLES, parts[i].range.first, parts[i].range.count);
    }
    if (two_sided) gl.Enable(GL_CULL_FACE);
  }

  void shadow_pass(const Scene& scene, const Mat4& light_vp) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, shadow_framebuffer);
    gl.Viewport(0, 0, config.shadow_map_size, config.shadow_map_size);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    gl.UseProgram(depth_program);
    auto m = to_float(light_vp);
    gl.UniformMatrix4fv(depth.view_proj, 1, GL_FALSE, m.data());
    // back faces into the map, pushed a little away: no acne on lit faces
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_FRONT);
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(1.5f, 3.0f);
    for (const auto& s : scene.shapes)
      if (s.colour.a > 0.5f) draw_shape(s, depth, false);
    gl.Disable(GL_POLYGON_OFFSET_FILL);
    gl.CullFace(GL_BACK);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  }

  const Image& render(const Scene& scene, double sim_time_s) {
    context->make_current();
    const CameraPose& pose = camera.update(scene, sim_time_s);
    Vec3 ground_centre{pose.target[0], pose.target[1], 0};
    Mat4 light_vp = light_view_projection(ground_centre);
    // pass 1: depth from the sun
    if (config.shadows) shadow_pass(scene, light_vp);
    // pass 2: the view, sky first
    int w = context->width();
    int h = context->height();
    gl.Viewport(0, 0, w, h);
    gl.ClearColor(kSky[0], kSky[1], kSky[2], 1);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.UseProgram(shape_program);
    if (config.shadows) {
      gl.ActiveTexture(GL_TEXTURE0);
      gl.BindTexture(GL_TEXTURE_2D, shadow_texture);
    }
    Mat4 view_proj = multiply(camera.projection(static_cast<double>(w) / h), camera.view());
    auto vp = to_float(view_proj);
    // shadow-map coordinates in [0, 1]: bias * light view-projection
    Mat4 bias = {0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0.5, 0.5, 0.5, 1};
    auto lm = to_float(multiply(bias, light_vp));
    for (GLuint program : {ground_program, shape_program}) {
      const Uniforms& u = program == shape_program ? shape : ground;
      gl.UseProgram(program);
      gl.UniformMatrix4fv(u.view_proj, 1, GL_FALSE, vp.data());
      gl.UniformMatrix4fv(u.light_matrix, 1, GL_FALSE, lm.data());
      gl.Uniform3f(u.eye, static_cast<float>(pose.eye[0]), static_cast<float>(pose.eye[1]),
                   static_cast<float>(pose.eye[2]));
    }
    gl.Enable(GL_CULL_FACE);
    // opaque shapes, then the ground (hidden parts fail the depth test early), then translucent ones
    translucent.clear();
    for (const auto& s : scene.shapes) {
      if (s.colour.a >= 0.999f)
        draw_shape(s, shape, true);
      else if (s.colour.a > 0.0f)
        translucent.push_back(&s);
    }
    if (scene.has_ground) draw_ground(pose);
    if (!translucent.empty()) {
      gl.UseProgram(shape_program);
      gl.Enable(GL_BLEND);
      gl.DepthMask(GL_FALSE);
      for (const SceneShape* s : translucent) draw_shape(*s, shape, true);
      gl.DepthMask(GL_TRUE);
      gl.Disable(GL_BLEND);
    }
    gl.UseProgram(0);
    downsample(context->read_pixels(), w, h);
    return image;
  }

  void draw_ground(const CameraPose& pose) {
    // a square around the point looked at, reaching past the fog distance
    double half = std::max(1.5 * config.fog_distance,
                           std::abs(pose.eye[2]) * 4.0 + config.fog_distance);
    gl.UseProgram(ground_program);
    float rot[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    gl.UniformMatrix3fv(ground.rot, 1, GL_TRUE, rot);
    gl.Uniform3f(ground.pos, static_cast<float>(pose.target[0]), static_cast<float>(pose.target[1]), 0);
    gl.Uniform3f(ground.scale, static_cast<float>(2 * half), static_cast<float>(2 * half), 1);
    gl.Uniform3f(ground.offset, 0, 0, 0);
    gl.Disable(GL_CULL_FACE);
    gl.DrawArrays(GL_TRIANGLES, meshes.quad.first, meshes.quad.count);
    gl.Enable(GL_CULL_FACE);
  }

  // box filter k x k blocks of the RGBA framebuffer (bottom row first) into the RGB image (top first)
  void downsample(std::span<const std::uint8_t> rgba, int w, int h) {
    const int k = config.antialias;
    const int out_w = image.width;
    const int out_h = image.height;
    (void)h;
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
        dst[i] = static_cast<std::uint8_t>((row_sums[static_cast<std::size_t>(i)] + area / 2) / area);
    }
  }
};

Renderer::Renderer(const RenderConfig& config, const CameraConfig& camera)
    : impl_(std::make_unique<Impl>(config, camera)) {}

Renderer::~Renderer() = default;

const Image& Renderer::render(const Scene& scene, double sim_time_s) {
  return impl_->render(scene, sim_time_s);
}

Camera& Renderer::camera() { return impl_->camera; }

const RenderConfig& Renderer::config() const { return impl_->config; }

const std::string& Renderer::gl_renderer() const { return impl_->renderer_name; }

Image snapshot(const Scene& scene, const CameraConfig& camera, const RenderConfig& config) {
  Renderer renderer(config, camera);
  return renderer.render(scene, 0.0);
}

}  // namespace playful::render

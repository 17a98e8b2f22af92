// The viewer's OpenGL drawing (gl_renderer.hpp).
#include "gl_renderer.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "gl_leak_scope.hpp"

namespace keyframe::view {

namespace {

// The template's lights, a parallel sun and a shadowless parallel fill, and the
// ground's finish: uniforms from its scenery block (set_scenery). The object's finish
// is POV-Ray's default, diffuse 0.6 and ambient 0.1, as the template gives it none.
constexpr const char* kLighting = R"(
uniform vec3 sun_direction;  // towards the sun, normalised
uniform vec3 sun_colour;     // times its brightness
uniform vec3 fill_direction;
uniform vec3 fill_colour;
uniform float ground_diffuse;
uniform float ground_ambient;
// The ground's light, in the sun or in the object's shadow, where only the shadowless
// fill and the ambient reach it.
vec3 ground_light(bool in_sun) {
  vec3 shade = vec3(ground_ambient) + fill_colour * ground_diffuse * max(fill_direction.y, 0.0);
  return in_sun ? shade + sun_colour * ground_diffuse * max(sun_direction.y, 0.0) : shade;
}
// POV-Ray renders in linear light (assumed_gamma 1.0) and writes sRGB.
vec3 to_srgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}
uniform float fog_distance;
uniform float fog_altitude;
// POV-Ray's ground fog: density 1 below fog_offset (the ground) and exp(-h / alt)
// above; transmission over a ray of `length` from height h0 rising by dy a unit.
float fog_transmission(float h0, float dy, float ray_length) {
  float a = fog_altitude;
  float integral;
  if (abs(dy) < 1e-6) {
    integral = ray_length * exp(-max(h0, 0.0) / a);
  } else {
    float h1 = h0 + dy * ray_length;
    integral = abs(a / dy * (exp(-max(min(h0, h1), 0.0) / a) - exp(-max(max(h0, h1), 0.0) / a)));
  }
  return exp(-integral / fog_distance);
}
)";

constexpr const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat3 rotation;      // the object's orientation
uniform vec3 offset;        // its position relative to the camera
uniform mat4 eye;           // world (relative to the camera) to eye
uniform mat4 projection;
// The shadow pass: each vertex along the sun's rays down onto the ground, where the
// object's shadow falls on the template's plane (the only surface it can fall on).
uniform bool shadow;
uniform float ground_height;  // the ground's y relative to the camera
uniform vec3 sun_direction;   // kLighting's
out vec3 world_normal;
out vec3 to_camera;
void main() {
  vec3 p = rotation * position + offset;
  if (shadow) p -= sun_direction * ((p.y - ground_height) / sun_direction.y);
  world_normal = rotation * normal;
  to_camera = -p;
  gl_Position = projection * eye * vec4(p, 1.0);
}
)";

constexpr const char* kMeshFragment = R"(
in vec3 world_normal;
in vec3 to_camera;
uniform vec3 colour;
uniform float specular;
uniform float alpha;  // below 1: a bounding sphere, seen through
uniform bool shadow;
uniform float ground_height;  // the ground's y relative to the camera
out vec4 result;
void main() {
  if (shadow) {
    // The fog between the camera and the shadow is not in shadow: only the ground's
    // share of the pixel, what the fog lets through, is darkened.
    float distance = length(to_camera);
    float seen = fog_transmission(-ground_height, -to_camera.y / max(distance, 1e-30), distance);
    // The ground's light in shadow over its light in the sun, in the sRGB values the
    // ground was written in.
    vec3 factor = pow(ground_light(false) / ground_light(true), vec3(1.0 / 2.2));
    result = vec4(mix(vec3(1.0), factor, seen), 1.0);
    return;
  }
  vec3 n = normalize(world_normal);
  vec3 v = normalize(to_camera);
  if (dot(n, v) < 0.0) n = -n;  // POV-Ray lights both sides of a surface
  vec3 light = vec3(0.1);
  vec3 highlight = vec3(0.0);
  for (int i = 0; i < 2; ++i) {
    vec3 l = i == 0 ? sun_direction : fill_direction;
    vec3 c = i == 0 ? sun_colour : fill_colour;
    light += c * 0.6 * max(dot(n, l), 0.0);
    highlight += c * specular * pow(max(dot(n, normalize(l + v)), 0.0), 60.0);
  }
  result = vec4(to_srgb(colour * light + highlight), alpha);
}
)";

// A triangle over the whole viewport; each pixel's ray meets the ground or the sky.
constexpr const char* kGroundVertex = R"(#version 330 core
out vec2 ndc;
void main() {
  vec2 corner = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  ndc = corner;
  gl_Position = vec4(corner, 0.0, 1.0);
}
)";

// The ground of templates/default.inc: a checker whose squares grow square_growth
// times a level with distance from the camera, each level alone over the first
// square_blend of its distances and blending into the next over the rest; the
// sky_sphere's gradient; the ground fog. Coordinates are relative to the camera; `pattern_origin` is the camera's x, z
// reduced modulo the coarsest checker's period, so large coordinates keep precision.
constexpr const char* kGroundFragment = R"(
in vec2 ndc;
uniform vec3 right;
uniform vec3 up;
uniform vec3 forward;
uniform vec2 tan_half;
uniform float near;
uniform float ground_height;  // the ground's y minus the camera's
uniform vec2 pattern_origin;
uniform float finest;
uniform float levels;
uniform float zoom;
uniform vec3 ground_light_colour;
uniform vec3 ground_dark_colour;
uniform float square_growth;
uniform float square_distance;
uniform float square_blend;
uniform vec3 sky_horizon;
uniform vec3 sky_band;
uniform float sky_band_at;
uniform vec3 sky_zenith;
uniform vec3 fog_colour;
out vec4 result;

vec3 checker(vec2 p, float level) {
  float s = finest * pow(square_growth, level);
  vec2 cell = floor(p / s);
  return mod(cell.x + cell.y, 2.0) < 0.5 ? ground_dark_colour : ground_light_colour;
}

vec3 sky(vec3 d) {
  float g = fract(d.y);
  return g < sky_band_at ? mix(sky_horizon, sky_band, g / sky_band_at)
                         : mix(sky_band, sky_zenith, (g - sky_band_at) / (1.0 - sky_band_at));
}

void main() {
  vec3 d = normalize(forward + ndc.x * tan_half.x * right + ndc.y * tan_half.y * up);
  float camera_height = -ground_height;  // above the ground
  vec3 colour;
  float depth = 1.0;
  if (d.y < 0.0 && ground_height < 0.0) {
    float t = ground_height / d.y;
    vec3 hit = d * t;
    vec2 p = pattern_origin + hit.xz;
    float f = min(1.0, log(max(1.0, zoom * t / (square_distance * finest))) / log(square_growth) / levels);
    float level = f * levels;
    float l0 = floor(level);
    float blend = clamp((level - l0 - square_blend) / (1.0 - square_blend), 0.0, 1.0);
    vec3 pigment = mix(checker(p, l0), checker(p, l0 + 1.0), blend);
    vec3 ground = pigment * ground_light(true);
    float seen = fog_transmission(camera_height, d.y, t);
    colour = mix(fog_colour, ground, seen);
    float eye_depth = dot(hit, forward);
    depth = clamp(1.0 - near / eye_depth, 0.0, 1.0);
  } else {
    float seen = d.y > 0.0 ? exp(-fog_altitude / d.y * exp(-max(camera_height, 0.0) / fog_altitude) / fog_distance) : 0.0;
    colour = mix(fog_colour, sky(d), seen);
  }
  gl_FragDepth = depth;
  result = vec4(to_srgb(colour), 1.0);
}
)";

constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 position;  // relative to the camera
layout(location = 1) in vec4 colour;
uniform mat4 eye;
uniform mat4 projection;
uniform float point_size;
out vec4 line_colour;
void main() {
  line_colour = colour;
  gl_Position = projection * eye * vec4(position, 1.0);
  gl_PointSize = point_size;
}
)";

constexpr const char* kLineFragment = R"(
in vec4 line_colour;
out vec4 result;
void main() { result = vec4(to_srgb(line_colour.rgb), line_colour.a); }
)";

constexpr const char* kPictureVertex = R"(#version 330 core
out vec2 uv;
void main() {
  vec2 corner = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  uv = vec2(corner.x * 0.5 + 0.5, 0.5 - corner.y * 0.5);
  gl_Position = vec4(corner, 0.0, 1.0);
}
)";

constexpr const char* kPictureFragment = R"(#version 330 core
in vec2 uv;
uniform sampler2D picture;
out vec4 result;
void main() { result = texture(picture, uv); }
)";

GLuint compile(GLenum type, const std::string& source) {
  const GLuint shader = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("internal error: a shader does not compile: ") + log);
  }
  return shader;
}

// A fragment shader's source is the version line, the lighting and its own text.
GLuint program(const char* vertex, const char* fragment, bool with_lighting = true) {
  const std::string fragment_source =
      with_lighting ? std::string("#version 330 core\n") + kLighting + fragment : fragment;
  const GLuint p = glCreateProgram();
  const GLuint v = compile(GL_VERTEX_SHADER, vertex);
  const GLuint f = compile(GL_FRAGMENT_SHADER, fragment_source);
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("internal error: a shader program does not link");
  return p;
}

GLint at(GLuint p, const char* name) { return glGetUniformLocation(p, name); }

void uniform(GLuint p, const char* name, Vec3 v) {
  glUniform3f(at(p, name), static_cast<float>(v.x), static_cast<float>(v.y),
              static_cast<float>(v.z));
}

struct Part {
  GLuint vao = 0, buffer = 0, indices = 0;
  GLsizei count = 0;
  Vec3 colour;
  double specular = 0.3;
};

// One object's triangles, as ViewedAnimation's shape of it.
struct Shape {
  std::vector<Part> parts;
  bool translucent = false;  // its bounding sphere
};

// A bounding sphere's opacity: the ground and the other objects show through it.
constexpr float kBoundingSphereAlpha = 0.55f;

}  // namespace

struct Renderer::Gl {
  GLuint mesh = 0, ground = 0, lines = 0, picture = 0;
  GLuint empty_vao = 0;
  GLuint line_vao = 0, line_buffer = 0;
  std::vector<Shape> shapes;  // every object's, in the plan's order
  // The offscreen framebuffers: multisampled, and resolved for reading.
  GLuint msaa_fbo = 0, msaa_colour = 0, msaa_depth = 0, resolve_fbo = 0, resolve_colour = 0;
  int fbo_width = 0, fbo_height = 0;

  void delete_framebuffers() {
    if (!msaa_fbo) return;
    glDeleteFramebuffers(1, &msaa_fbo);
    glDeleteRenderbuffers(1, &msaa_colour);
    glDeleteRenderbuffers(1, &msaa_depth);
    glDeleteFramebuffers(1, &resolve_fbo);
    glDeleteRenderbuffers(1, &resolve_colour);
    msaa_fbo = 0;
  }

  void clear_shapes() {
    for (Shape& shape : shapes) {
      for (Part& part : shape.parts) {
        glDeleteVertexArrays(1, &part.vao);
        glDeleteBuffers(1, &part.buffer);
        glDeleteBuffers(1, &part.indices);
      }
    }
    shapes.clear();
  }
};

Renderer::Renderer() : gl_(new Gl) {
  const GlLeakScope gl_calls;
  gl_->mesh = program(kMeshVertex, kMeshFragment);
  gl_->ground = program(kGroundVertex, kGroundFragment);
  gl_->lines = program(kLineVertex, kLineFragment);
  gl_->picture = program(kPictureVertex, kPictureFragment, false);
  glGenVertexArrays(1, &gl_->empty_vao);
  glGenVertexArrays(1, &gl_->line_vao);
  glGenBuffers(1, &gl_->line_buffer);
  glBindVertexArray(gl_->line_vao);
  glBindBuffer(GL_ARRAY_BUFFER, gl_->line_buffer);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 7 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
}

Renderer::~Renderer() {
  const GlLeakScope gl_calls;
  gl_->clear_shapes();
  glDeleteProgram(gl_->mesh);
  glDeleteProgram(gl_->ground);
  glDeleteProgram(gl_->lines);
  glDeleteProgram(gl_->picture);
  glDeleteVertexArrays(1, &gl_->empty_vao);
  glDeleteVertexArrays(1, &gl_->line_vao);
  glDeleteBuffers(1, &gl_->line_buffer);
  gl_->delete_framebuffers();
  delete gl_;
}

namespace {

Part make_part(const MeshPart& mesh) {
  Part part;
  part.colour = mesh.colour;
  part.specular = std::clamp(0.4 * (1 - mesh.roughness), 0.0, 0.4);
  std::vector<float> vertices;
  vertices.reserve(mesh.positions.size() * 6);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    for (Vec3 v : {mesh.positions[i], mesh.normals[i]}) {
      vertices.insert(vertices.end(),
                      {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)});
    }
  }
  glGenVertexArrays(1, &part.vao);
  glBindVertexArray(part.vao);
  glGenBuffers(1, &part.buffer);
  glBindBuffer(GL_ARRAY_BUFFER, part.buffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
               vertices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  glGenBuffers(1, &part.indices);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, part.indices);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  part.count = static_cast<GLsizei>(mesh.indices.size());
  glBindVertexArray(0);
  return part;
}

// The parts with the mesh program `p` in use and the object placed.
void draw_parts(GLuint p, const std::vector<Part>& parts, float alpha) {
  glUniform1f(at(p, "alpha"), alpha);
  for (const Part& part : parts) {
    uniform(p, "colour", part.colour);
    glUniform1f(at(p, "specular"), static_cast<float>(part.specular));
    glBindVertexArray(part.vao);
    glDrawElements(GL_TRIANGLES, part.count, GL_UNSIGNED_INT, nullptr);
  }
}

}  // namespace

void Renderer::set_animation(ViewedAnimation& animation) {
  const GlLeakScope gl_calls;
  gl_->clear_shapes();
  trails_.clear();
  for (std::size_t i = 0; i < animation.object_count(); ++i) {
    Shape shape;
    shape.translucent = animation.shape(i).bounding_sphere;
    for (const MeshPart& mesh : animation.shape(i).mesh) shape.parts.push_back(make_part(mesh));
    gl_->shapes.push_back(std::move(shape));
    trails_.push_back(
        {animation.trail_points(i), animation.trail_times(i), animation.key_positions(i)});
  }
  camera_path_ = animation.camera_path();
}

namespace {

void push_vertex(std::vector<float>& out, Vec3 p, Vec3 camera, Vec3 colour) {
  const Vec3 r = p - camera;
  out.insert(out.end(), {static_cast<float>(r.x), static_cast<float>(r.y), static_cast<float>(r.z),
                         static_cast<float>(colour.x), static_cast<float>(colour.y),
                         static_cast<float>(colour.z), 1.0f});
}

// The template's scenery block, for the shaders that draw with it.
void set_scenery(GLuint p, const Scenery& scenery) {
  uniform(p, "sun_direction", normalized(scenery.sun_direction));
  uniform(p, "sun_colour", scenery.sun_colour * scenery.sun_brightness);
  uniform(p, "fill_direction", normalized(scenery.fill_direction));
  uniform(p, "fill_colour", scenery.fill_colour);
  glUniform1f(at(p, "ground_diffuse"), static_cast<float>(scenery.ground_diffuse));
  glUniform1f(at(p, "ground_ambient"), static_cast<float>(scenery.ground_ambient));
}

}  // namespace

// What every pass of one picture shares.
struct Renderer::Frame {
  const DrawRequest& request;
  const Projection& eye;
  std::array<float, 16> rotation;
  std::array<float, 16> lens;
  // The template's fog, from the animation camera (KF_Camera_Location and the rest):
  // the ground's and the shadow's.
  float fog_distance;
  float fog_altitude;
  double height_above;  // KF_Height
  double view_length;   // KF_View

  explicit Frame(const DrawRequest& r)
      : request(r),
        eye(r.eye),
        rotation(eye_rotation(r.eye)),
        lens(infinite_perspective(r.eye, r.near)),
        height_above(std::max(r.animation_camera.location.y - r.ground.y, r.object_radius)),
        view_length(length(r.animation_camera.look_at - r.animation_camera.location)) {
    const double altitude = std::max(height_above, view_length / 2);
    fog_distance = static_cast<float>(r.scenery.fog_distance * altitude);
    fog_altitude = static_cast<float>(altitude);
  }
};

void Renderer::draw(const DrawRequest& request, int x, int y, int width, int height) {
  const GlLeakScope gl_calls;
  const Frame frame(request);
  begin(frame, x, y, width, height);
  if (!request.transparent) draw_ground(frame);
  // The objects, after their shadows on the ground; the bounding spheres last, so that
  // the lines inside and behind them show through.
  if (!request.transparent && request.eye.location.y > request.ground.y) draw_shadow(frame);
  draw_objects(frame, false);
  if (!request.transparent && (request.trail || request.orbit_extras)) {
    std::vector<float> lines, points;
    add_trail(frame, lines, points);
    if (request.orbit_extras) add_camera(frame, lines, points);
    draw_lines(frame, lines, points);
  }
  draw_objects(frame, true);
  glBindVertexArray(0);
  glDisable(GL_SCISSOR_TEST);
}

void Renderer::begin(const Frame& frame, int x, int y, int width, int height) {
  glViewport(x, y, width, height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(x, y, width, height);
  if (frame.request.transparent) {
    glClearColor(0, 0, 0, 0);
  } else {
    const Vec3 fog = frame.request.scenery.fog_colour;
    glClearColor(static_cast<float>(fog.x), static_cast<float>(fog.y), static_cast<float>(fog.z),
                 1);
  }
  glClearDepth(1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
}

// The sky, the fog and the ground, ray cast for every pixel.
void Renderer::draw_ground(const Frame& frame) {
  const DrawRequest& request = frame.request;
  const Projection& eye = frame.eye;
  const Scenery& scenery = request.scenery;
  const GLuint p = gl_->ground;
  glUseProgram(p);
  set_scenery(p, scenery);
  uniform(p, "right", eye.right);
  uniform(p, "up", eye.up);
  uniform(p, "forward", eye.forward);
  glUniform2f(at(p, "tan_half"), static_cast<float>(eye.tan_half_width),
              static_cast<float>(eye.tan_half_height));
  glUniform1f(at(p, "near"), static_cast<float>(request.near));
  // The template's rule for the squares, from the same camera.
  // KF_Zoom, 2 tan(angle / 2) of POV-Ray's horizontal angle: the planned image's width
  // at the vertical field of view drawn (a window of another shape keeps that one).
  const double zoom = 2 * eye.tan_half_height * request.planned_aspect;
  const double finest = request.ground.finest;
  const double growth = scenery.square_growth;
  const double reach = scenery.square_reach * std::max(frame.height_above, frame.view_length);
  const double levels =
      std::max(1.0, std::ceil(std::log(reach * zoom / finest) / std::log(growth)));
  const double period = 2 * finest * std::pow(growth, levels + 1);
  glUniform1f(at(p, "ground_height"), static_cast<float>(request.ground.y - eye.location.y));
  glUniform2f(at(p, "pattern_origin"), static_cast<float>(std::fmod(eye.location.x, period)),
              static_cast<float>(std::fmod(eye.location.z, period)));
  glUniform1f(at(p, "finest"), static_cast<float>(finest));
  glUniform1f(at(p, "levels"), static_cast<float>(levels));
  glUniform1f(at(p, "zoom"), static_cast<float>(zoom));
  glUniform1f(at(p, "fog_distance"), frame.fog_distance);
  glUniform1f(at(p, "fog_altitude"), frame.fog_altitude);
  uniform(p, "ground_light_colour", scenery.ground_light);
  uniform(p, "ground_dark_colour", scenery.ground_dark);
  glUniform1f(at(p, "square_growth"), static_cast<float>(growth));
  glUniform1f(at(p, "square_distance"), static_cast<float>(scenery.square_distance));
  glUniform1f(at(p, "square_blend"), static_cast<float>(scenery.square_blend));
  uniform(p, "sky_horizon", scenery.sky_horizon);
  uniform(p, "sky_band", scenery.sky_band);
  glUniform1f(at(p, "sky_band_at"), static_cast<float>(scenery.sky_band_at));
  uniform(p, "sky_zenith", scenery.sky_zenith);
  uniform(p, "fog_colour", scenery.fog_colour);
  glBindVertexArray(gl_->empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

// The mesh program with the camera, for the objects' shadows and themselves.
void Renderer::use_mesh(const Frame& frame) {
  const DrawRequest& request = frame.request;
  const GLuint p = gl_->mesh;
  glUseProgram(p);
  set_scenery(p, request.scenery);
  glUniformMatrix4fv(at(p, "eye"), 1, GL_FALSE, frame.rotation.data());
  glUniformMatrix4fv(at(p, "projection"), 1, GL_FALSE, frame.lens.data());
  glUniform1f(at(p, "ground_height"), static_cast<float>(request.ground.y - frame.eye.location.y));
}

// An object's pose, for the mesh program in use.
void Renderer::place(const Frame& frame, const Pose& pose) {
  const GLuint p = gl_->mesh;
  const Mat3 m = rotation_matrix(pose.orientation);
  float r[9];
  for (int c = 0; c < 3; ++c) {
    const Vec3 column = m.column(c);
    r[c * 3 + 0] = static_cast<float>(column.x);
    r[c * 3 + 1] = static_cast<float>(column.y);
    r[c * 3 + 2] = static_cast<float>(column.z);
  }
  glUniformMatrix3fv(at(p, "rotation"), 1, GL_FALSE, r);
  uniform(p, "offset", pose.position - frame.eye.location);
}

// Multiplies the ground by the share of its light that is not the sun's, once (the
// stencil keeps overlapping triangles, of one object or of two, from darkening it twice).
void Renderer::draw_shadow(const Frame& frame) {
  use_mesh(frame);
  const GLuint p = gl_->mesh;
  glUniform1f(at(p, "fog_distance"), frame.fog_distance);
  glUniform1f(at(p, "fog_altitude"), frame.fog_altitude);
  glUniform1i(at(p, "shadow"), 1);
  glEnable(GL_STENCIL_TEST);
  glClear(GL_STENCIL_BUFFER_BIT);
  glStencilFunc(GL_EQUAL, 0, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ZERO, GL_SRC_COLOR);
  glDepthMask(GL_FALSE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1, -1);
  for (std::size_t i = 0; i < gl_->shapes.size(); ++i) {
    place(frame, frame.request.poses[i]);
    for (const Part& part : gl_->shapes[i].parts) {
      glBindVertexArray(part.vao);
      glDrawElements(GL_TRIANGLES, part.count, GL_UNSIGNED_INT, nullptr);
    }
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_STENCIL_TEST);
}

// The solid objects, or the bounding spheres over what is drawn: each sphere's depth
// first, so that only its near side is blended, once (its far side would darken it
// twice).
void Renderer::draw_objects(const Frame& frame, bool translucent) {
  use_mesh(frame);
  glUniform1i(at(gl_->mesh, "shadow"), 0);
  const std::vector<Shape>& shapes = gl_->shapes;
  if (translucent) {
    glEnable(GL_BLEND);
    // A transparent picture's alpha is the coverage: the sphere's over nothing.
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  }
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (shapes[i].translucent != translucent) continue;
    place(frame, frame.request.poses[i]);
    if (!translucent) {
      draw_parts(gl_->mesh, shapes[i].parts, 1);
      continue;
    }
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    draw_parts(gl_->mesh, shapes[i].parts, 1);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    draw_parts(gl_->mesh, shapes[i].parts, kBoundingSphereAlpha);
  }
  glDisable(GL_BLEND);
}

// Each object's path, travelled and ahead of it, and a point at every key; vertices
// relative to the camera.
void Renderer::add_trail(const Frame& frame, std::vector<float>& lines,
                         std::vector<float>& points) const {
  for (std::size_t object = 0; object < trails_.size(); ++object) {
    add_trail(frame, trails_[object], frame.request.poses[object].position, lines, points);
  }
}

void Renderer::add_trail(const Frame& frame, const Trail& trail, Vec3 now,
                         std::vector<float>& lines, std::vector<float>& points) const {
  const DrawRequest& request = frame.request;
  const Vec3 origin = frame.eye.location;
  const Vec3 travelled = request.scenery.trail_travelled_colour;
  const Vec3 ahead = request.scenery.trail_ahead_colour;
  for (std::size_t i = 1; i < trail.points.size(); ++i) {
    const Vec3 a = trail.points[i - 1], b = trail.points[i];
    const double ta = trail.times[i - 1], tb = trail.times[i];
    if (tb <= request.time) {
      push_vertex(lines, a, origin, travelled);
      push_vertex(lines, b, origin, travelled);
    } else if (ta >= request.time) {
      push_vertex(lines, a, origin, ahead);
      push_vertex(lines, b, origin, ahead);
    } else {
      push_vertex(lines, a, origin, travelled);
      push_vertex(lines, now, origin, travelled);
      push_vertex(lines, now, origin, ahead);
      push_vertex(lines, b, origin, ahead);
    }
  }
  for (Vec3 k : trail.keys) push_vertex(points, k, origin, request.scenery.trail_key_colour);
}

// The orbit view's: the animation camera's path, and its frustum out to the object.
void Renderer::add_camera(const Frame& frame, std::vector<float>& lines,
                          std::vector<float>& points) const {
  const DrawRequest& request = frame.request;
  const Vec3 origin = frame.eye.location;
  const Vec3 yellow{1.0, 0.9, 0.1};  // the viewer's own: no template draws a camera
  for (std::size_t i = 1; i < camera_path_.size(); ++i) {
    push_vertex(lines, camera_path_[i - 1], origin, yellow);
    push_vertex(lines, camera_path_[i], origin, yellow);
  }
  const Projection seen =
      projection(request.animation_camera, request.planned_aspect, request.planned_aspect);
  const double reach = length(request.animation_camera.look_at - seen.location);
  Vec3 corners[4];
  for (int c = 0; c < 4; ++c) {
    const double sx = (c == 0 || c == 3) ? -1 : 1, sy = c < 2 ? -1 : 1;
    corners[c] = seen.location + (seen.forward + seen.right * (sx * seen.tan_half_width) +
                                  seen.up * (sy * seen.tan_half_height)) *
                                     reach;
  }
  for (int c = 0; c < 4; ++c) {
    push_vertex(lines, seen.location, origin, yellow);
    push_vertex(lines, corners[c], origin, yellow);
    push_vertex(lines, corners[c], origin, yellow);
    push_vertex(lines, corners[(c + 1) % 4], origin, yellow);
  }
  push_vertex(points, seen.location, origin, yellow);
}

// Lines of 1 pixel and points of 7, all in one draw each.
void Renderer::draw_lines(const Frame& frame, const std::vector<float>& lines,
                          const std::vector<float>& points) {
  const GLuint p = gl_->lines;
  glUseProgram(p);
  glUniformMatrix4fv(at(p, "eye"), 1, GL_FALSE, frame.rotation.data());
  glUniformMatrix4fv(at(p, "projection"), 1, GL_FALSE, frame.lens.data());
  glEnable(GL_PROGRAM_POINT_SIZE);
  glBindVertexArray(gl_->line_vao);
  glBindBuffer(GL_ARRAY_BUFFER, gl_->line_buffer);
  glUniform1f(at(p, "point_size"), 1);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines.size() * sizeof(float)), lines.data(),
               GL_STREAM_DRAW);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines.size() / 7));
  glUniform1f(at(p, "point_size"), 7);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(points.size() * sizeof(float)),
               points.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(points.size() / 7));
}

void Renderer::draw_offscreen(const DrawRequest& request, int width, int height) {
  const GlLeakScope gl_calls;
  if (gl_->fbo_width != width || gl_->fbo_height != height || !gl_->msaa_fbo) {
    gl_->delete_framebuffers();
    glGenFramebuffers(1, &gl_->msaa_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, gl_->msaa_fbo);
    glGenRenderbuffers(1, &gl_->msaa_colour);
    glBindRenderbuffer(GL_RENDERBUFFER, gl_->msaa_colour);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              gl_->msaa_colour);
    glGenRenderbuffers(1, &gl_->msaa_depth);
    glBindRenderbuffer(GL_RENDERBUFFER, gl_->msaa_depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH24_STENCIL8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              gl_->msaa_depth);
    glGenFramebuffers(1, &gl_->resolve_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, gl_->resolve_fbo);
    glGenRenderbuffers(1, &gl_->resolve_colour);
    glBindRenderbuffer(GL_RENDERBUFFER, gl_->resolve_colour);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              gl_->resolve_colour);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("cannot make an offscreen framebuffer of " + std::to_string(width) +
                               "x" + std::to_string(height));
    }
    gl_->fbo_width = width;
    gl_->fbo_height = height;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->msaa_fbo);
  draw(request, 0, 0, width, height);
}

std::vector<std::uint8_t> Renderer::draw_to_pixels(const DrawRequest& request, int width,
                                                   int height) {
  const GlLeakScope gl_calls;
  draw_offscreen(request, width, height);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->msaa_fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, gl_->resolve_fbo);
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->resolve_fbo);
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  // GL's first row is the bottom one.
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int r = 0; r < height / 2; ++r) {
    std::swap_ranges(pixels.begin() + static_cast<std::ptrdiff_t>(r * row),
                     pixels.begin() + static_cast<std::ptrdiff_t>((r + 1) * row),
                     pixels.begin() + static_cast<std::ptrdiff_t>((height - 1 - r) * row));
  }
  return pixels;
}

unsigned Renderer::make_texture(const std::vector<std::uint8_t>& rgba, int width, int height) {
  const GlLeakScope gl_calls;
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               rgba.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return texture;
}

void Renderer::delete_texture(unsigned texture) {
  const GlLeakScope gl_calls;
  const GLuint t = texture;
  glDeleteTextures(1, &t);
}

void Renderer::draw_picture(unsigned texture, int x, int y, int width, int height) {
  const GlLeakScope gl_calls;
  glViewport(x, y, width, height);
  glDisable(GL_DEPTH_TEST);
  glUseProgram(gl_->picture);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture);
  glUniform1i(at(gl_->picture, "picture"), 0);
  glBindVertexArray(gl_->empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
}

}  // namespace keyframe::view

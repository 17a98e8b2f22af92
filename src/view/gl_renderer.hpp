// The viewer's drawing, in OpenGL 3.3 core: every object lit by the template's sun and
// fill light, the template's checkered ground and sky (ray cast per pixel, so the
// ground reaches the horizon at every scale), the trail, the keys, and in the orbit
// view the animation camera's path and its view frustum. Everything is drawn relative
// to the camera's location (view_projection.hpp). Needs a current GL context.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "keyframe/gltf/glider_mesh.hpp"
#include "keyframe/input/scenery.hpp"
#include "keyframe/motion/interpolate.hpp"
#include "keyframe/view/view_projection.hpp"
#include "keyframe/view/viewed_animation.hpp"

namespace keyframe::view {

// One picture's contents.
struct DrawRequest {
  Projection eye;
  double near = 0.01;        // the near plane's distance
  std::vector<Pose> poses;   // every object's, in the plan's order
  bool transparent = false;  // the objects alone, no scenery: everything else at alpha 0
  GroundRule ground;
  Scenery scenery;           // the template's block: colours, lights, fog, the squares' rule
  double object_radius = 1;  // the largest object's, as the template's scenery takes it
  // The animation camera's view at this time, for the ground's scale rule (it follows
  // that camera, as the template does) and, in the orbit view, for its frustum.
  CameraView animation_camera;
  bool trail = false;         // each path, travelled and ahead, and a marker at every key
  double time = 0;            // which part of the trail is travelled
  bool orbit_extras = false;  // the camera's path and its frustum
  double planned_aspect = 4.0 / 3.0;
};

class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // What stays between frames (again on a reload).
  void set_animation(ViewedAnimation& animation);

  // Draws into the bound framebuffer's viewport (x, y, width, height in pixels).
  void draw(const DrawRequest& request, int x, int y, int width, int height);

  // Draws into an offscreen framebuffer of width x height with 4x multisampling and
  // returns its pixels, RGBA, top row first.
  std::vector<std::uint8_t> draw_to_pixels(const DrawRequest& request, int width, int height);
  // The same drawing, left in the offscreen framebuffer (the benchmark's frame).
  void draw_offscreen(const DrawRequest& request, int width, int height);

  // A texture of RGBA pixels (top row first) drawn over the viewport, for POV-Ray's
  // picture of the same moment.
  void draw_picture(unsigned texture, int x, int y, int width, int height);
  unsigned make_texture(const std::vector<std::uint8_t>& rgba, int width, int height);
  void delete_texture(unsigned texture);

 private:
  // One picture's passes, in order.
  struct Frame;
  struct Trail {
    std::vector<Vec3> points;
    std::vector<double> times;
    std::vector<Vec3> keys;
  };
  void begin(const Frame& frame, int x, int y, int width, int height);  // GL state, clear
  void draw_ground(const Frame& frame);                                 // fog, sky, ground
  void draw_shadow(const Frame& frame);
  void use_mesh(const Frame& frame);
  void place(const Frame& frame, const Pose& pose);
  void draw_objects(const Frame& frame, bool translucent);
  void add_trail(const Frame& frame, std::vector<float>& lines, std::vector<float>& points) const;
  void add_trail(const Frame& frame, const Trail& trail, Vec3 now, std::vector<float>& lines,
                 std::vector<float>& points) const;
  void add_camera(const Frame& frame, std::vector<float>& lines, std::vector<float>& points) const;
  void draw_lines(const Frame& frame, const std::vector<float>& lines,
                  const std::vector<float>& points);

  struct Gl;
  Gl* gl_;
  std::vector<Trail> trails_;  // every object's
  std::vector<Vec3> camera_path_;
};

}  // namespace keyframe::view

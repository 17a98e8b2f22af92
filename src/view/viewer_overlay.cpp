// The window's overlay (viewer_loop.hpp): the status, the reload banner, the keys'
// help and the timeline, drawn by Dear ImGui over the view.
#include <epoxy/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "backends/imgui_impl_opengl3.h"
#include "backends/imgui_impl_sdl.h"
#include "viewer_loop.hpp"

namespace keyframe::view {

namespace {

constexpr const char* kHelp =
    "Space      play, pause\n"
    "Left Right a frame back, on\n"
    "PgUp PgDn  previous, next key\n"
    "Home End   first, last frame\n"
    "[ ]        half, double rate\n"
    "L  loop    T  trail\n"
    "C  orbit camera (drag, wheel)\n"
    "P  POV-Ray this moment\n"
    "V  beside the live view\n"
    "S  save the view (PNG)\n"
    "H  help    Q  quit\n"
    "Drag the timeline to scrub.";

// A colour of the scenery block as the overlay's 8-bit one.
ImU32 overlay_colour(Vec3 c) {
  const auto byte = [](double v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255));
  };
  return IM_COL32(byte(c.x), byte(c.y), byte(c.z), 255);
}

}  // namespace

std::string short_number(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return text;
}

void ViewerLoop::draw_overlay() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplSDL2_NewFrame();
  ImGui::NewFrame();
  const ImGuiIO& io = ImGui::GetIO();
  const float width = io.DisplaySize.x, height = io.DisplaySize.y;
  draw_status();
  if (!picture_texture_) draw_labels(width, height);
  if (!banner_.empty()) draw_banner(width);
  if (help_) draw_help(width, height);
  draw_timeline(width, height);
  ImGui::Render();
  glViewport(0, 0, static_cast<int>(io.DisplaySize.x * io.DisplayFramebufferScale.x),
             static_cast<int>(io.DisplaySize.y * io.DisplayFramebufferScale.y));
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

// Top left: the time, the frame, the segment and speed, the playback and the modes.
void ViewerLoop::draw_status() {
  const double t = clock_.time();
  ViewedAnimation& a = *animation_;
  ImGui::SetNextWindowPos(ImVec2(8, 8));
  ImGui::SetNextWindowBgAlpha(0.55f);
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoNav);
  ImGui::Text("t %s / %s s   frame %llu / %llu", short_number(t, 6).c_str(),
              short_number(a.end(), 6).c_str(), static_cast<unsigned long long>(clock_.frame()),
              static_cast<unsigned long long>(clock_.frame_count()));
  // A line an object, its own keys counted, the first few of a large scene; a key file
  // alone is unnamed.
  const bool named = a.plan().scene.named_objects;
  const std::size_t listed = std::min(a.object_count(), kStatusObjects);
  for (std::size_t i = 0; i < listed; ++i) {
    const std::string name = named ? a.plan().objects[i].name + ": " : "";
    const std::size_t keys = a.object_key_count(i);
    if (keys > 1) {
      const std::size_t segment = a.segment(i, t);
      ImGui::Text("%skey %zu to %zu of %zu   speed %s units/s", name.c_str(), segment, segment + 1,
                  keys, short_number(a.rates(i, t).speed).c_str());
    } else {
      ImGui::Text("%sone key   speed 0 units/s", name.c_str());
    }
  }
  if (listed < a.object_count()) {
    ImGui::Text("and %zu objects more, %zu keys in all", a.object_count() - listed, a.key_count());
  }
  ImGui::Text("%s x%s%s%s%s", clock_.playing() ? "playing" : "paused",
              short_number(clock_.rate(), 3).c_str(), clock_.loop() ? "  loop" : "",
              trail_ ? "  trail" : "", orbit_view_ ? "  orbit camera" : "  animation camera");
  if (snapshot_.poll() == PovraySnapshot::State::rendering) {
    ImGui::Text("POV-Ray: rendering %d%%", static_cast<int>(snapshot_.progress() * 100));
  } else if (picture_texture_) {
    ImGui::Text(side_by_side_ ? "live view | POV-Ray's frame (V)"
                              : "POV-Ray's frame (V: beside the live view)");
  }
  ImGui::TextDisabled("H: keys");
  ImGui::End();
}

// A scene file's objects named where they are: above each object's sphere, centred on
// it, so that a small object is not hidden by its own name (for a bounding sphere the
// name is all that tells which object it stands in for).
void ViewerLoop::draw_labels(float width, float height) {
  ViewedAnimation& a = *animation_;
  if (!a.plan().scene.named_objects || width <= 0 || height <= 0) return;
  const DrawRequest seen = request(static_cast<double>(width) / height);
  const int w = static_cast<int>(width), h = static_cast<int>(height);
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  for (std::size_t i = 0; i < a.object_count(); ++i) {
    const Vec3 centre = seen.poses[i].position;
    const auto at = image_point(seen.eye, centre, w, h);
    const auto top = image_point(seen.eye, centre + seen.eye.up * a.plan().objects[i].radius, w, h);
    if (!at || !top) continue;
    const std::string& name = a.plan().objects[i].name;
    const ImVec2 size = ImGui::CalcTextSize(name.c_str());
    const ImVec2 corner(static_cast<float>(at->x) - size.x / 2,
                        static_cast<float>(std::min(top->y, at->y)) - size.y - 4);
    draw->AddRectFilled(ImVec2(corner.x - 3, corner.y - 1),
                        ImVec2(corner.x + size.x + 3, corner.y + size.y + 1),
                        IM_COL32(0, 0, 0, 140), 3);
    draw->AddText(corner, IM_COL32(255, 255, 255, 255), name.c_str());
  }
}

// Top centre, in red: a reload's errors.
void ViewerLoop::draw_banner(float width) {
  ImGui::SetNextWindowPos(ImVec2(width / 2, 8), ImGuiCond_Always, ImVec2(0.5f, 0));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::PushStyleColor(ImGuiCol_WindowBg, IM_COL32(120, 20, 20, 230));
  ImGui::Begin("##banner", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoNav);
  ImGui::TextUnformatted(banner_.c_str());
  ImGui::TextUnformatted("(the last good animation plays on; save the file again to reload)");
  ImGui::End();
  ImGui::PopStyleColor();
}

// Bottom right, above the timeline: the object is at the centre.
void ViewerLoop::draw_help(float width, float height) {
  ImGui::SetNextWindowPos(ImVec2(width - 8, height - kTimelineHeight - 8), ImGuiCond_Always,
                          ImVec2(1, 1));
  ImGui::SetNextWindowBgAlpha(0.75f);
  ImGui::Begin("Keys", nullptr,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoInputs |
                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoNav);
  ImGui::TextUnformatted(kHelp);
  ImGui::End();
}

// Every object's keys a mark each, in the trail's key colour, and the time a handle.
void ViewerLoop::draw_timeline(float width, float height) {
  const ViewedAnimation& a = *animation_;
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const float top = height - kTimelineHeight, margin = kTimelineMargin;
  draw->AddRectFilled(ImVec2(0, top), ImVec2(width, height), IM_COL32(20, 24, 32, 200));
  const float x0 = margin, x1 = width - margin, mid = top + kTimelineHeight / 2;
  draw->AddLine(ImVec2(x0, mid), ImVec2(x1, mid), IM_COL32(160, 170, 190, 255), 2);
  const double span = std::max(a.end() - a.start(), 1e-12);
  const auto x_of = [&](double time) {
    return x0 + static_cast<float>((time - a.start()) / span) * (x1 - x0);
  };
  const ImU32 key = overlay_colour(a.plan().scenery.trail_key_colour);
  for (const double k : a.key_times()) {
    const float x = x_of(k);
    draw->AddLine(ImVec2(x, mid - 8), ImVec2(x, mid + 8), key, 2);
  }
  const float now_x = x_of(clock_.time());
  draw->AddTriangleFilled(ImVec2(now_x - 6, top + 2), ImVec2(now_x + 6, top + 2),
                          ImVec2(now_x, mid), IM_COL32(255, 200, 40, 255));
  draw->AddLine(ImVec2(now_x, top + 2), ImVec2(now_x, height - 2), IM_COL32(255, 200, 40, 255), 2);
}

}  // namespace keyframe::view

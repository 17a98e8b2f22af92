// Writing stage: one frame's POV-Ray scene.
#include "keyframe/output/scene_writer.hpp"

#include "keyframe/motion/subframe_offset.hpp"

namespace keyframe {

PovMatrix pov_matrix(const Pose& pose) {
  const Mat3 r = rotation_matrix(pose.orientation);
  const Vec3 ix = r.column(0), iy = r.column(1), iz = r.column(2);
  // POV-Ray multiplies row vectors by the matrix: its first three triples are the
  // images of x, y and z, the columns of our column-vector matrix.
  return {{ix.x, ix.y, ix.z, iy.x, iy.y, iy.z, iz.x, iz.y, iz.z, pose.position.x, pose.position.y,
           pose.position.z}};
}

namespace {

void append_value(std::string& out, double v) { append_number(out, v); }

void append_value(std::string& out, Vec3 v) { append_vector(out, v); }

void append_value(std::string& out, PixelOffset v) { append_vector2(out, v.x, v.y); }

template <typename Value>
void append_declare(std::string& out, const char* name, Value value) {
  out += "#declare ";
  out += name;
  out += " = ";
  append_value(out, value);
  out += ";\n";
}

// The look_at camera's own vectors, built as POV-Ray builds them (right = sky x forward,
// up = forward x right, the direction's length from the horizontal angle), with the
// sub-frame's offset added to the direction: the ray of screen point (u, v) in
// [-0.5, 0.5]^2 is direction + u right + v up, so offset / image size of right and up
// moves every sample by the offset in pixels, at any resolution. With the offset <0, 0>
// it renders the frame's look_at camera pixel for pixel (render.subframe-offset).
void append_subframe_camera(std::string& out, double aspect) {
  out +=
      "// This sub-frame's view is shifted by KF_Subframe_Offset pixels (a stratified pattern\n"
      "// across the sub-frames, docs/motion-blur.md), so that their mean antialiases the\n"
      "// frame: the look_at camera's own vectors, with the shift added to the direction.\n"
      "#declare KF_Camera_Forward = vnormalize(KF_Camera_Look_At - KF_Camera_Location);\n"
      "#declare KF_Camera_Right = vnormalize(vcross(KF_Camera_Sky, KF_Camera_Forward)) * ";
  append_number(out, aspect);
  out +=
      ";\n"
      "#declare KF_Camera_Up = vnormalize(vcross(KF_Camera_Forward, KF_Camera_Right));\n"
      "camera {\n"
      "  perspective\n"
      "  location KF_Camera_Location\n"
      "  right KF_Camera_Right\n"
      "  up KF_Camera_Up\n"
      "  direction KF_Camera_Forward * ";
  append_number(out, aspect);
  out +=
      " / (2 * tan(radians(KF_Camera_Angle) / 2))\n"
      "    + KF_Subframe_Offset.x / image_width * KF_Camera_Right"
      " + KF_Subframe_Offset.y / image_height * KF_Camera_Up\n"
      "}\n\n";
}

// An object's pose as `prefix` Position, Orientation (w, x, y, z) and Transform.
void append_pose(std::string& out, const std::string& prefix, const Pose& pose) {
  append_declare(out, (prefix + "Position").c_str(), pose.position);
  const Quat& q = pose.orientation;
  out += "#declare " + prefix + "Orientation = <";
  append_number(out, q.w);
  for (double c : {q.x, q.y, q.z}) {
    out += ", ";
    append_number(out, c);
  }
  out += ">;\n";
  out += "#declare " + prefix + "Transform = transform { matrix <";
  const PovMatrix m = pov_matrix(pose);
  for (int i = 0; i < 12; ++i) {
    if (i > 0) out += i % 3 == 0 ? ",  " : ", ";
    append_number(out, m.v[i]);
  }
  out += "> }\n";
}

// A scene file's objects, each placed by its own transform: first those the template's
// KF_Object shows (made for KF_Object_Radius, the largest object's, so scaled to each
// one's own), kept as KF_Template_Object; then each `pov` include's, included with
// KF_Object_Radius its object's radius and KF_Object undefined, so that an include that
// forgets to declare it stops the render with its name instead of showing another's.
void append_named_objects(std::string& out, const SceneSettings& settings,
                          const std::deque<PlannedObject>& objects) {
  out += "#declare KF_Template_Object = KF_Object;\n";
  for (const PlannedObject& object : objects) {
    out += "\n// " + object.name +
           (object.pov_include.empty() ? ": the template's KF_Object\n"
                                       : ": " + object.pov_include + "\n");
    if (object.pov_include.empty()) {
      out += "object { KF_Template_Object";
      if (object.radius != settings.object_radius) {
        out += " scale ";
        append_number(out, object.radius / settings.object_radius);
      }
    } else {
      append_declare(out, "KF_Object_Radius", object.radius);
      out += "#undef KF_Object\n#include \"" + object.pov_include + "\"\n";
      out += "#ifndef (KF_Object)\n  #error \"" + object.pov_include +
             " declares no KF_Object\"\n#end\n";
      out += "object { KF_Object";
    }
    out += " transform { KF_" + object.name + "_Transform } }\n";
  }
}

}  // namespace

void write_scene(std::string& out, const SceneSettings& settings,
                 const std::deque<PlannedObject>& objects, const FrameState& frame) {
  out.clear();
  const CameraView& camera = frame.camera;

  const bool subframe = frame.subframe >= 0;
  out += "// Frame ";
  out += std::to_string(frame.index);
  if (subframe) {
    out += ", sub-frame ";
    out += std::to_string(frame.subframe);
    out += " of ";
    out += std::to_string(settings.blur.subframes);
    out += " (motion blur),";
  }
  out += " of an animation made by keyframe; regenerate it rather than edit it.\n";
  if (!subframe && settings.blur.enabled()) {
    // The renderer finds the sub-frames by their names; this line is for the reader,
    // and makes the scene change whenever the blur does.
    out += "// Motion blur: its image is the mean of sub-frames _s00 .. _s";
    out += std::to_string((settings.blur.subframes - 1) / 10);
    out += std::to_string((settings.blur.subframes - 1) % 10);
    out += " (shutter ";
    append_number(out, settings.blur.shutter);
    out += " of the frame interval), in linear light.\n";
  }
  out += "#version 3.7;\n\n";
  append_declare(out, "KF_Frame", static_cast<double>(frame.index));
  append_declare(out, "KF_Frame_Count", static_cast<double>(settings.frame_count));
  if (subframe) {
    append_declare(out, "KF_Subframe", static_cast<double>(frame.subframe));
    append_declare(out, "KF_Subframes", static_cast<double>(settings.blur.subframes));
    append_declare(out, "KF_Subframe_Offset",
                   subframe_offset(settings.blur.subframes, frame.subframe));
  }
  append_declare(out, "KF_Time", frame.time);
  if (!settings.named_objects) {
    append_pose(out, "KF_", frame.poses.front());
  } else {
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const std::string prefix = "KF_" + objects[i].name + "_";
      append_pose(out, prefix, frame.poses[i]);
      append_declare(out, (prefix + "Radius").c_str(), objects[i].radius);
    }
  }
  append_declare(out, "KF_Camera_Location", camera.location);
  append_declare(out, "KF_Camera_Look_At", camera.look_at);
  append_declare(out, "KF_Camera_Sky", camera.sky);
  append_declare(out, "KF_Camera_Angle", camera.angle_degrees);
  append_declare(out, "KF_Camera_Min", settings.camera_min);
  append_declare(out, "KF_Camera_Max", settings.camera_max);
  append_declare(out, "KF_Object_Radius", settings.object_radius);
  append_declare(out, "KF_Path_Min", settings.path.min);
  append_declare(out, "KF_Path_Max", settings.path.max);
  append_declare(out, "KF_Path_Center", settings.path.center);
  append_declare(out, "KF_Path_Radius", settings.path.radius);
  append_declare(out, "KF_Path_Step", settings.path.largest_step);

  out += '\n';
  if (!settings.trail_include.empty()) {
    out += "#include \"";
    out += settings.trail_include;
    out += "\"\n";
  }
  out += "#include \"";
  out += settings.template_include;
  out += "\"\n";
  out += "#ifndef (KF_Object)\n  #error \"the template ";
  out += settings.template_include;
  out += " declares no KF_Object\"\n#end\n\n";

  if (subframe) {
    append_subframe_camera(out, settings.aspect);
  } else {
    out += "camera {\n  perspective\n  location KF_Camera_Location\n  sky KF_Camera_Sky\n";
    out += "  up y\n  right x * ";
    append_number(out, settings.aspect);
    out += "\n  angle KF_Camera_Angle\n  look_at KF_Camera_Look_At\n}\n\n";
  }
  if (settings.named_objects) {
    append_named_objects(out, settings, objects);
  } else {
    out += "object { KF_Object transform { KF_Transform } }\n";
  }
}

}  // namespace keyframe

// The frame manifest (frame_manifest.hpp): its patterns name exactly the files
// output_files.hpp names, and its text is what docs/frame-manifest.md says.
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>

#include "keyframe/output/frame_files.hpp"
#include "keyframe/output/frame_manifest.hpp"

namespace keyframe {
namespace {

// A printf pattern applied as the tools apply it (one number, or two).
std::string printed(const std::string& pattern, unsigned long long a, int b = -1) {
  char out[512];
  if (b < 0) {
    std::snprintf(out, sizeof out, pattern.c_str(), a);
  } else {
    std::snprintf(out, sizeof out, pattern.c_str(), a, b);
  }
  return out;
}

TEST(FrameManifest, PatternsNameTheFramesAsTheWriterDoes) {
  for (const std::string prefix : {"f_", "out/a b_", "100%_", "dir/", ""}) {
    for (const int digits : {4, 5, 7}) {
      // The patterns hold the name part: the directory is where the manifest is.
      const std::string strip = prefix.substr(0, prefix.rfind('/') + 1);
      for (const unsigned long long i : {0ULL, 7ULL, 9999ULL, 123456ULL}) {
        EXPECT_EQ(strip + printed(scene_pattern(prefix, digits), i), frame_path(prefix, i, digits))
            << prefix << " " << digits << " " << i;
        for (const int k : {0, 3, 63}) {
          EXPECT_EQ(strip + printed(subframe_scene_pattern(prefix, digits), i, k),
                    subframe_path(prefix, i, digits, k));
        }
        std::string png = frame_path(prefix, i, digits);
        png.replace(png.size() - 4, 4, ".png");
        EXPECT_EQ(strip + printed(image_pattern(prefix, digits), i), png);
      }
    }
  }
}

TEST(FrameManifest, NamedAfterThePrefixAndNeverAFrame) {
  EXPECT_EQ(frame_manifest_path("out/f_"), "out/f_frames.txt");
  EXPECT_FALSE(is_frame_file_name("out/f_", frame_manifest_path("out/f_")));
}

TEST(FrameManifest, HoldsEveryKeyOnALineOfItsOwn) {
  FrameManifest m;
  m.prefix = "out/fly-by_";
  m.frames = 121;
  m.digits = 4;
  m.subframes = 3;
  m.shutter = 0.25;
  m.fps = 29.97;
  m.t0 = -0.5;
  m.width = 320;
  m.height = 240;
  m.templates = {"default.inc", "fly-by_trail.inc"};
  EXPECT_EQ(frame_manifest_text(m),
            "# keyframe's frames for the tools beside them (docs/frame-manifest.md)\n"
            "format=1\n"
            "prefix=fly-by_\n"
            "frames=121\n"
            "digits=4\n"
            "subframes=3\n"
            "shutter=0.25\n"
            "fps=29.97\n"
            "t0=-0.5\n"
            "width=320\n"
            "height=240\n"
            "template=default.inc\n"
            "template=fly-by_trail.inc\n"
            "scene=fly-by_%04d.pov\n"
            "subframe_scene=fly-by_%04d_s%02d.pov\n"
            "image=fly-by_%04d.png\n"
            "first=fly-by_0000.pov\n"
            "last=fly-by_0120.pov\n"
            "pov_scene=concat(\"fly-by_\", str(KF_Render_Frame, -4, 0), \".pov\")\n"
            "pov_subframe_scene=concat(\"fly-by_\", str(KF_Render_Frame, -4, 0), \"_s\", "
            "str(KF_Render_Subframe, -2, 0), \".pov\")\n");
}

TEST(FrameManifest, EscapesThePrefixInPovRayStrings) {
  FrameManifest m;
  m.prefix = "a\"b\\c_";
  m.frames = 1;
  const std::string text = frame_manifest_text(m);
  EXPECT_NE(text.find("pov_scene=concat(\"a\\\"b\\\\c_\", "), std::string::npos) << text;
}

TEST(FrameManifest, RefusesAPrefixWithALineBreak) {
  FrameManifest m;
  m.prefix = "a\nb_";
  EXPECT_THROW(frame_manifest_text(m), std::runtime_error);
}

}  // namespace
}  // namespace keyframe

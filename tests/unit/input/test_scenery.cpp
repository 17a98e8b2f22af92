// The template's scenery block: what it reads, what it leaves to POV-Ray, and every
// error, with its line and column.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "keyframe/input/scenery.hpp"

namespace keyframe {
namespace {

constexpr const char* kBegin = "// keyframe-scenery: begin\n";
constexpr const char* kEnd = "// keyframe-scenery: end\n";

std::string block(const std::string& lines) { return kBegin + lines + kEnd; }

struct Read {
  std::optional<Scenery> scenery;
  Diagnostics diagnostics{"look.inc"};
};

Read read(const std::string& text) {
  Read r;
  r.scenery = read_scenery(text, r.diagnostics);
  return r;
}

// The one error a text gives, as the user sees it.
std::string only_error(const std::string& text) {
  const Read r = read(text);
  EXPECT_FALSE(r.scenery) << text;
  EXPECT_EQ(r.diagnostics.error_count(), 1u) << text;
  if (r.diagnostics.items().empty()) return "";
  return r.diagnostics.format(r.diagnostics.items().front());
}

void expect_vec(Vec3 v, double x, double y, double z) {
  EXPECT_EQ(v.x, x);
  EXPECT_EQ(v.y, y);
  EXPECT_EQ(v.z, z);
}

TEST(Scenery, TheDefaultsAreTheDefaultTemplatesBlockAsItIsNow) {
  std::ifstream in(KEYFRAME_SOURCE_DIR "/templates/default.inc", std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const Read r = read(text.str());
  ASSERT_TRUE(r.scenery);
  EXPECT_FALSE(r.diagnostics.has_errors());
  // Every field, as a whole: the built-in copy is the template's own block.
  EXPECT_EQ(std::memcmp(&*r.scenery, &default_scenery(), sizeof(Scenery)), 0);
}

TEST(Scenery, ATemplateWithoutTheBlockIsTheDefaults) {
  const Read r = read("#declare KF_Object = sphere { 0, 1 }\n#declare KF_Ground_Dark = 0.5;\n");
  ASSERT_TRUE(r.scenery);
  EXPECT_TRUE(r.diagnostics.items().empty());
  expect_vec(r.scenery->ground_dark, default_scenery().ground_dark.x,
             default_scenery().ground_dark.y, default_scenery().ground_dark.z);
}

TEST(Scenery, ItsDeclarationsReplaceTheDefaultsAndNothingElse) {
  const Read r = read("#declare KF_Object = sphere { 0, 1 }\n" +
                      block("#declare KF_Ground_Dark = <0.9, 0.1, 0.2>;\n"
                            "#declare KF_Fog_Distance = 35;\n"));
  ASSERT_TRUE(r.scenery);
  expect_vec(r.scenery->ground_dark, 0.9, 0.1, 0.2);
  EXPECT_EQ(r.scenery->fog_distance, 35);
  expect_vec(r.scenery->ground_light, default_scenery().ground_light.x,
             default_scenery().ground_light.y, default_scenery().ground_light.z);
  EXPECT_EQ(r.scenery->sun_brightness, default_scenery().sun_brightness);
}

TEST(Scenery, ANumberGivenForAVectorIsThatNumberThreeTimesAsInPovRay) {
  const Read r = read(block("#declare KF_Fill_Colour = 0.25;\n"));
  ASSERT_TRUE(r.scenery);
  expect_vec(r.scenery->fill_colour, 0.25, 0.25, 0.25);
}

TEST(Scenery, TakesCommentsBlanksTabsSignsAndWindowsLineEnds) {
  const Read r =
      read(block("\r\n"
                 "  // a comment\r\n"
                 "\t#declare\tKF_Sun_Direction=<-1,+2.5e0 , .5>;  // and another\r\n"
                 "#declare KF_Sky_Band_At = 1.;\r\n"));
  ASSERT_TRUE(r.scenery) << (r.diagnostics.items().empty()
                                 ? ""
                                 : r.diagnostics.format(r.diagnostics.items().front()));
  expect_vec(r.scenery->sun_direction, -1, 2.5, 0.5);
  EXPECT_EQ(r.scenery->sky_band_at, 1);
}

TEST(Scenery, NamesTheViewerDoesNotDrawWithAreTheTemplates) {
  const Read r = read(block("#declare KF_My_Own = <1, 2, 3>;\n#declare KF_Count = 7;\n"));
  ASSERT_TRUE(r.scenery);
  EXPECT_TRUE(r.diagnostics.items().empty());
}

TEST(Scenery, LinesOutsideTheBlockAreLeftToPovRay) {
  const Read r =
      read("#declare KF_Fog_Distance = 2 * 3;\n" + block("") + "#declare KF_Sun_Colour = rgb 1;\n");
  ASSERT_TRUE(r.scenery);
  EXPECT_EQ(r.scenery->fog_distance, default_scenery().fog_distance);
}

TEST(Scenery, EveryOtherLineInTheBlockIsAnErrorAtItsColumn) {
  const std::string form =
      "expected '#declare KF_Name = number;' or '#declare KF_Name = <x, y, z>;' in the scenery "
      "block, found ";
  const struct {
    const char* line;
    std::string error;
  } cases[] = {
      {"#local KF_Fog_Distance = 20;", "look.inc:2:1: error: " + form + "'#local'"},
      {"  fog { distance 20 }", "look.inc:2:3: error: " + form + "'fog'"},
      {"#declareKF_Fog_Distance = 20;",
       "look.inc:2:9: error: expected a space after '#declare' in the scenery block, found "
       "'KF_Fog_Distance'"},
      {"#declare Fog = 20;",
       "look.inc:2:10: error: expected a name starting 'KF_' in the scenery block, found 'Fog'"},
      {"#declare KF_Fog_Distance 20;",
       "look.inc:2:26: error: expected '=' in the scenery block, found '20;'"},
      {"#declare KF_Fog_Distance = 20",
       "look.inc:2:30: error: expected ';' in the scenery block, found the end of the line"},
      {"#declare KF_Fog_Distance = 20 * 2;",
       "look.inc:2:31: error: expected ';' in the scenery block, found '*'"},
      {"#declare KF_Fog_Distance = 20; 3",
       "look.inc:2:32: error: expected the end of the line in the scenery block, found '3'"},
      {"#declare KF_Fog_Distance = twenty;",
       "look.inc:2:28: error: expected a number in the scenery block, found 'twenty'"},
      {"#declare KF_Fog_Distance = ;",
       "look.inc:2:28: error: expected a number in the scenery block, found ';'"},
      {"#declare KF_Fog_Distance = 1e999;", "look.inc:2:28: error: '1e999' is out of range"},
      {"#declare KF_Fog_Distance = inf;", "look.inc:2:28: error: 'inf' is not a finite number"},
      {"#declare KF_Sun_Colour = <1, 1>;",
       "look.inc:2:31: error: expected ',' in the scenery block, found '>;'"},
      {"#declare KF_Sun_Colour = <1, 1, 1;",
       "look.inc:2:34: error: expected '>' in the scenery block, found ';'"},
      {"#declare KF_Sun_Colour = rgb <1, 1, 1>;",
       "look.inc:2:26: error: expected a number in the scenery block, found 'rgb'"},
      {"#declare KF_Ground_Diffuse = <0.8, 0.8, 0.8>;",
       "look.inc:2:30: error: KF_Ground_Diffuse is a number, not a vector <x, y, z>"},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(only_error(block(std::string(c.line) + "\n")), c.error) << c.line;
  }
}

TEST(Scenery, ANameDeclaredTwiceIsAnError) {
  EXPECT_EQ(
      only_error(block("#declare KF_Fog_Distance = 20;\n\n#declare KF_Fog_Distance = 30;\n")),
      "look.inc:4:28: error: KF_Fog_Distance is declared twice in the scenery block (first on "
      "line 2)");
}

TEST(Scenery, TheBlockMustBeOneWithABeginAndAnEnd) {
  EXPECT_EQ(only_error(std::string("\n") + kBegin + "#declare KF_Fog_Distance = 20;\n"),
            "look.inc:2:1: error: the scenery block has no end line '// keyframe-scenery: end'");
  EXPECT_EQ(only_error(std::string("#declare KF_Fog_Distance = 20;\n  ") + kEnd),
            "look.inc:2:3: error: the end of a scenery block that has no '// keyframe-scenery: "
            "begin' before it");
  EXPECT_EQ(only_error(block("") + kBegin + kEnd),
            "look.inc:3:1: error: a second scenery block: keyframe reads one (the first begins on "
            "line 1)");
}

TEST(Scenery, ReportsEveryBadLineButStopsAtTheLimit) {
  std::string lines;
  for (int i = 0; i < 80; ++i) lines += "oops\n";
  const Read r = read(block(lines));
  EXPECT_FALSE(r.scenery);
  EXPECT_EQ(r.diagnostics.error_count(), 50u);
}

}  // namespace
}  // namespace keyframe

// The scene file's parser: what it reads, which texts are scene files, and every error,
// with its line, column and message.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "keyframe/input/scene_file.hpp"

namespace keyframe {
namespace {

struct Parsed {
  SceneFile scene;
  Diagnostics diagnostics{"scene.txt"};
};

Parsed parse(const std::string& text) {
  Parsed p;
  p.scene = parse_scene_file(text, p.diagnostics);
  return p;
}

std::vector<std::string> errors_of(const Parsed& p) {
  std::vector<std::string> out;
  for (const Diagnostic& d : p.diagnostics.items()) out.push_back(p.diagnostics.format(d));
  return out;
}

// The one error a text gives, as the user sees it.
std::string only_error(const std::string& text) {
  const Parsed p = parse(text);
  EXPECT_EQ(p.diagnostics.error_count(), 1u) << text;
  EXPECT_EQ(p.diagnostics.items().size(), 1u) << text;
  if (p.diagnostics.items().empty()) return "";
  return p.diagnostics.format(p.diagnostics.items().front());
}

// The error a bad second line gives after a good first one, which stays read.
std::string error_on_line_2(const std::string& line) {
  const Parsed p = parse("object first first.key\n" + line + "\n");
  EXPECT_EQ(p.diagnostics.error_count(), 1u) << line;
  EXPECT_EQ(p.scene.objects.size(), 1u) << line;
  if (p.diagnostics.items().empty()) return "";
  return p.diagnostics.format(p.diagnostics.items().front());
}

const std::string kForm =
    "object NAME KEYFILE [radius R] [pov FILE] [mesh FILE] [weight W] [translation MODE] "
    "[rotation MODE]";

void expect_at(const SourcePosition& where, std::uint32_t line, std::uint32_t column) {
  EXPECT_EQ(where.line, line);
  EXPECT_EQ(where.column, column);
}

TEST(SceneFile, ReadsEveryWordInAnyOrderWithCommentsAndQuotedPaths) {
  const Parsed p = parse(
      "\xEF\xBB\xBF# t is shared\r\n"
      "object glider  glider.key\r\n"
      "\r\n"
      "  object ball \"my keys.key\" weight 2 mesh ball.glb\tpov ball.inc radius 0.5 # a ball\r\n"
      "object Moon_2 moon.key radius +1e-1 pov \"a # b.inc\" weight 0 mesh \"m.gltf\"#done\r\n"
      "\t# the end\r\n"
      "object last last.key");
  ASSERT_TRUE(p.diagnostics.items().empty()) << errors_of(p).front();
  ASSERT_EQ(p.scene.objects.size(), 4u);
  const SceneObject& glider = p.scene.objects[0];
  EXPECT_EQ(glider.name, "glider");
  expect_at(glider.where, 2, 1);  // columns count after the byte-order mark
  EXPECT_EQ(glider.keys.path, "glider.key");
  expect_at(glider.keys.where, 2, 16);
  EXPECT_FALSE(glider.radius);
  EXPECT_FALSE(glider.pov);
  EXPECT_FALSE(glider.mesh);
  EXPECT_EQ(glider.weight, 1);

  const SceneObject& ball = p.scene.objects[1];
  EXPECT_EQ(ball.name, "ball");
  expect_at(ball.where, 4, 3);
  EXPECT_EQ(ball.keys.path, "my keys.key");
  expect_at(ball.keys.where, 4, 15);
  EXPECT_EQ(ball.radius, 0.5);
  ASSERT_TRUE(ball.pov);
  EXPECT_EQ(ball.pov->path, "ball.inc");
  expect_at(ball.pov->where, 4, 56);
  ASSERT_TRUE(ball.mesh);
  EXPECT_EQ(ball.mesh->path, "ball.glb");
  expect_at(ball.mesh->where, 4, 43);
  EXPECT_EQ(ball.weight, 2);

  const SceneObject& moon = p.scene.objects[2];
  EXPECT_EQ(moon.name, "Moon_2");
  EXPECT_EQ(moon.radius, 0.1);
  ASSERT_TRUE(moon.pov);
  EXPECT_EQ(moon.pov->path, "a # b.inc");  // a '#' in quotes is the path's
  ASSERT_TRUE(moon.mesh);
  EXPECT_EQ(moon.mesh->path, "m.gltf");
  EXPECT_EQ(moon.weight, 0);

  EXPECT_EQ(p.scene.objects[3].name, "last");
  expect_at(p.scene.objects[3].where, 7, 1);
}

TEST(SceneFile, TakesALoneCrAsALineEndAndANameOfTheLongestLength) {
  const std::string longest(kMaxObjectNameLength, 'n');
  const Parsed p = parse("object a a.key\robject " + longest + " b.key\r");
  ASSERT_TRUE(p.diagnostics.items().empty()) << errors_of(p).front();
  ASSERT_EQ(p.scene.objects.size(), 2u);
  EXPECT_EQ(p.scene.objects[1].name, longest);
  expect_at(p.scene.objects[1].keys.where, 2, 33);
}

TEST(SceneFile, ALineThatDoesNotStartWithObjectIsAnError) {
  EXPECT_EQ(error_on_line_2("  thing ball ball.key"),
            "scene.txt:2:3: error: expected '" + kForm + "', found 'thing'");
  EXPECT_EQ(error_on_line_2("0, 0,0,0, 0,1,0, 0"),
            "scene.txt:2:1: error: expected '" + kForm + "', found '0,'");
  EXPECT_EQ(error_on_line_2("\"object\" ball ball.key"),
            "scene.txt:2:1: error: expected '" + kForm + "', found '\"object\"'");
  EXPECT_EQ(error_on_line_2("objects ball ball.key"),
            "scene.txt:2:1: error: expected '" + kForm + "', found 'objects'");
}

TEST(SceneFile, ObjectNeedsANameAndAKeyFile) {
  EXPECT_EQ(error_on_line_2("object"), "scene.txt:2:7: error: expected a NAME after 'object' (" +
                                           kForm + "), found the end of the line");
  EXPECT_EQ(error_on_line_2("object   # no name"),
            "scene.txt:2:7: error: expected a NAME after 'object' (" + kForm +
                "), found the end of the line");
  EXPECT_EQ(error_on_line_2("object ball  "),
            "scene.txt:2:12: error: expected a KEYFILE after the name 'ball', found the end of "
            "the line");
  EXPECT_EQ(error_on_line_2("object ball radius 2"),
            "scene.txt:2:13: error: expected a KEYFILE after the name 'ball', found the word "
            "'radius'");
}

TEST(SceneFile, ANameIsLettersDigitsAndUnderscoreOfBoundedLength) {
  EXPECT_EQ(error_on_line_2("object my-ball ball.key"),
            "scene.txt:2:8: error: expected a NAME of letters, digits and '_' after 'object', "
            "found 'my-ball'");
  EXPECT_EQ(error_on_line_2("object \"ball\" ball.key"),
            "scene.txt:2:8: error: expected a NAME of letters, digits and '_' after 'object', "
            "found '\"ball\"'");
  EXPECT_EQ(error_on_line_2("object b\xC3\xA4ll ball.key"),
            "scene.txt:2:8: error: expected a NAME of letters, digits and '_' after 'object', "
            "found 'b\\xC3\\xA4ll'");
  const std::string too_long(kMaxObjectNameLength + 1, 'n');
  EXPECT_EQ(error_on_line_2("object " + too_long + " ball.key"),
            "scene.txt:2:8: error: the name '" + too_long +
                "' is 25 characters long, more than 24: it becomes part of POV-Ray names such "
                "as KF_" +
                too_long + "_Orientation");
}

TEST(SceneFile, ANameUsedTwiceIsAnErrorAtTheSecondNamingTheFirstsLine) {
  const Parsed p = parse(
      "object ball a.key\n"
      "object glider g.key\n"
      "object ball b.key\n"
      "object Glider c.key\n");
  EXPECT_EQ(errors_of(p),
            (std::vector<std::string>{
                "scene.txt:3:8: error: the name 'ball' is taken already, on line 1",
                "scene.txt:4:8: error: the name 'Glider' is taken already, on line 2 as "
                "'glider': names must differ in more than case"}));
  ASSERT_EQ(p.scene.objects.size(), 2u);
  EXPECT_EQ(p.scene.objects[0].keys.path, "a.key");
}

TEST(SceneFile, ANameTheFramesUseForThemselvesIsReserved) {
  // KF_Object_Radius and KF_Path_Radius are every frame's own.
  const Parsed p = parse("object Object a.key\nobject path b.key\nobject pathway c.key\n");
  EXPECT_EQ(errors_of(p),
            (std::vector<std::string>{
                "scene.txt:1:8: error: the name 'Object' is reserved: the frames already declare "
                "KF_Object_... names of their own (reserved: Object, Path, Camera, Trail, Frame, "
                "Subframe, Template, in any case)",
                "scene.txt:2:8: error: the name 'path' is reserved: the frames already declare "
                "KF_path_... names of their own (reserved: Object, Path, Camera, Trail, Frame, "
                "Subframe, Template, in any case)"}));
  ASSERT_EQ(p.scene.objects.size(), 1u);
  EXPECT_EQ(p.scene.objects[0].name, "pathway");
}

TEST(SceneFile, AnUnknownWordIsAnErrorWithTheNearestKnownWord) {
  const std::string expected =
      "scene.txt:2:20: error: expected one of 'radius', 'pov', 'mesh', 'weight', 'translation' or "
      "'rotation' after "
      "KEYFILE, found ";
  EXPECT_EQ(error_on_line_2("object ball b.key  raduis 2"),
            expected + "'raduis'; did you mean 'radius'?");
  EXPECT_EQ(error_on_line_2("object ball b.key  radus 2"),
            expected + "'radus'; did you mean 'radius'?");
  EXPECT_EQ(error_on_line_2("object ball b.key  radiuss 2"),
            expected + "'radiuss'; did you mean 'radius'?");
  EXPECT_EQ(error_on_line_2("object ball b.key  wieght 2"),
            expected + "'wieght'; did you mean 'weight'?");
  EXPECT_EQ(error_on_line_2("object ball b.key  pvo b.inc"),
            expected + "'pvo'; did you mean 'pov'?");
  EXPECT_EQ(error_on_line_2("object ball b.key  meh b.glb"),
            expected + "'meh'; did you mean 'mesh'?");
  EXPECT_EQ(error_on_line_2("object ball b.key  rad 2"), expected + "'rad'");
  EXPECT_EQ(error_on_line_2("object ball b.key  colour red"), expected + "'colour'");
  EXPECT_EQ(error_on_line_2("object ball b.key  \"radius\" 2"), expected + "'\"radius\"'");
  EXPECT_EQ(error_on_line_2("object ball b.key  object moon m.key"),
            expected + "'object' (one object a line)");
}

TEST(SceneFile, AWordWithoutItsValueIsAnError) {
  EXPECT_EQ(error_on_line_2("object ball b.key radius"),
            "scene.txt:2:25: error: expected a number after 'radius', found the end of the line");
  EXPECT_EQ(error_on_line_2("object ball b.key weight # none"),
            "scene.txt:2:25: error: expected a number after 'weight', found the end of the line");
  EXPECT_EQ(error_on_line_2("object ball b.key pov mesh b.glb"),
            "scene.txt:2:23: error: expected a FILE after 'pov', found the word 'mesh'");
  EXPECT_EQ(error_on_line_2("object ball b.key mesh"),
            "scene.txt:2:23: error: expected a FILE after 'mesh', found the end of the line");
}

TEST(SceneFile, ARadiusIsAFiniteNumberAbove0) {
  const std::string expected =
      "scene.txt:2:26: error: expected a finite number above 0 for radius, found ";
  for (const char* bad : {"0", "-0", "-1", "big", "inf", "nan", "1e400", "0x1", "\"2\"", "2,"}) {
    EXPECT_EQ(error_on_line_2(std::string("object ball b.key radius ") + bad),
              expected + "'" + bad + "'");
  }
  const Parsed p = parse("object ball b.key radius 1e-300\n");
  ASSERT_EQ(p.scene.objects.size(), 1u);
  EXPECT_EQ(p.scene.objects[0].radius, 1e-300);
}

TEST(SceneFile, AWeightIsAFiniteNumberOf0OrMore) {
  const std::string expected =
      "scene.txt:2:26: error: expected a finite number of 0 or more for weight, found ";
  for (const char* bad : {"-1", "-1e-9", "heavy", "inf", "1e400", "+-1"}) {
    EXPECT_EQ(error_on_line_2(std::string("object ball b.key weight ") + bad),
              expected + "'" + bad + "'");
  }
  const Parsed p =
      parse("object ball b.key weight 0\nobject moon m.key weight -0\nobject c c weight 3\n");
  ASSERT_TRUE(p.diagnostics.items().empty()) << errors_of(p).front();
  EXPECT_EQ(p.scene.objects[0].weight, 0);
  EXPECT_EQ(p.scene.objects[1].weight, 0);
  EXPECT_EQ(p.scene.objects[2].weight, 3);
}

TEST(SceneFile, AWordGivenTwiceOnALineIsAnError) {
  EXPECT_EQ(error_on_line_2("object ball b.key radius 1 weight 2 radius 1"),
            "scene.txt:2:37: error: 'radius' is given twice on this line (first at column 19)");
  EXPECT_EQ(error_on_line_2("object ball b.key pov a.inc pov a.inc"),
            "scene.txt:2:29: error: 'pov' is given twice on this line (first at column 19)");
}

TEST(SceneFile, PathsInQuotesHoldBlanksButNoQuote) {
  EXPECT_EQ(error_on_line_2("object ball \"my keys.key"),
            "scene.txt:2:13: error: the path '\"my keys.key' has no closing '\"'");
  EXPECT_EQ(error_on_line_2("object ball \"my \"keys\".key\""),
            "scene.txt:2:17: error: a '\"' inside a path: a path in quotes runs from one '\"' to "
            "the next and cannot hold one");
  EXPECT_EQ(error_on_line_2("object ball my\"keys.key"),
            "scene.txt:2:15: error: a '\"' inside a path: a path in quotes runs from one '\"' to "
            "the next and cannot hold one");
  EXPECT_EQ(error_on_line_2("object ball b.key pov \"\""),
            "scene.txt:2:23: error: expected a path between the quotes, found \"\"");
}

TEST(SceneFile, AFileWithNoObjectIsAnError) {
  const std::string expected =
      "scene.txt:1:1: error: the scene file holds no object: expected lines '" + kForm + "'";
  EXPECT_EQ(only_error(""), expected);
  EXPECT_EQ(only_error("# only a comment\n\n  \t\n"), expected);
  EXPECT_EQ(only_error("\xEF\xBB\xBF"), expected);
}

TEST(SceneFile, NoObjectOfWeightAbove0IsAnErrorAtTheFirstWeight) {
  EXPECT_EQ(only_error("object a a.key weight 0\nobject b b.key  weight 0.0\n"),
            "scene.txt:1:23: error: no object is framed: at least one needs a weight above 0");
  // An object left out for its errors may have been the one framed: no second message.
  const Parsed p = parse("object a a.key weight 0\nobject b b.key weight 1 raduis 2\n");
  EXPECT_EQ(p.diagnostics.error_count(), 1u);
}

TEST(SceneFile, TheWholeFileIsCheckedWhateverTheDiagnosticsHeldBefore) {
  Diagnostics diagnostics("scene.txt");
  diagnostics.error({9, 9}, "an error of the caller's");
  parse_scene_file("object a a.key weight 0\n", diagnostics);
  ASSERT_EQ(diagnostics.items().size(), 2u);
  EXPECT_EQ(diagnostics.format(diagnostics.items()[1]),
            "scene.txt:1:23: error: no object is framed: at least one needs a weight above 0");
}

TEST(SceneFile, EveryBadLineIsReportedAndLeftOut) {
  const Parsed p = parse(
      "object a a.key radius -1 weight -1\n"
      "object b b.key\n"
      "objet c c.key\n"
      "object d d.key mesh\n");
  EXPECT_EQ(errors_of(p),
            (std::vector<std::string>{
                "scene.txt:1:23: error: expected a finite number above 0 for radius, found '-1'",
                "scene.txt:1:33: error: expected a finite number of 0 or more for weight, found "
                "'-1'",
                "scene.txt:3:1: error: expected '" + kForm + "', found 'objet'",
                "scene.txt:4:20: error: expected a FILE after 'mesh', found the end of the line"}));
  ASSERT_EQ(p.scene.objects.size(), 1u);
  EXPECT_EQ(p.scene.objects[0].name, "b");
}

TEST(SceneFile, StopsAfterTheKeyFilesNumberOfErrors) {
  std::string text;
  for (int i = 0; i < 80; ++i) text += "thing\n";
  const Parsed p = parse(text);
  ASSERT_EQ(p.diagnostics.items().size(), 51u);
  EXPECT_EQ(p.diagnostics.format(p.diagnostics.items().back()),
            "scene.txt:50:1: error: too many errors; stopping here");
}

TEST(SceneFile, TextThatIsNotUtf8IsAnErrorAsInKeyFiles) {
  EXPECT_EQ(error_on_line_2("object ball b\xE9.key"),
            "scene.txt:2:14: error: byte 0xE9 is not UTF-8: expected UTF-8 text (save the file as "
            "UTF-8; it may be Latin-1 or another legacy encoding)");
  EXPECT_EQ(error_on_line_2("object ball b.key # caf\xE9"),
            "scene.txt:2:24: error: byte 0xE9 is not UTF-8: expected UTF-8 text (save the file as "
            "UTF-8; it may be Latin-1 or another legacy encoding)");
  EXPECT_EQ(error_on_line_2(std::string("object ball b.key\0", 18)),
            "scene.txt:2:18: error: NUL byte (0x00): expected text; is this a binary file?");
  EXPECT_EQ(only_error(std::string("\xFF\xFEo\0b\0", 6)),
            "scene.txt:1:1: error: the file is UTF-16 text: expected UTF-8 (or ASCII); save it as "
            "UTF-8");
  EXPECT_EQ(error_on_line_2("object ball " + std::string(70000, 'k')),
            "scene.txt:2:1: error: line 2 is 70012 bytes long, more than the limit of 65536: this "
            "does not look like a scene file");
  const Parsed p = parse("object b\xC3\xA4r_path \"b\xC3\xA4r.key\"\n");  // UTF-8 in a path
  ASSERT_EQ(p.diagnostics.error_count(), 1u);
  const Parsed utf8 = parse("object bear \"b\xC3\xA4r.key\" # \xE2\x9C\x93\n");
  ASSERT_TRUE(utf8.diagnostics.items().empty()) << errors_of(utf8).front();
  EXPECT_EQ(utf8.scene.objects[0].keys.path, "b\xC3\xA4r.key");
}

// The indented block that follows the first line of `text` after `from` ending in
// `marker`, its lines without their indent: an example in a doc.
std::string block_after(const std::string& text, const std::string& from,
                        const std::string& marker) {
  std::istringstream in(text.substr(std::min(text.find(from), text.size())));
  std::string line, block;
  bool found = false;
  while (std::getline(in, line)) {
    const bool indented = line.rfind("    ", 0) == 0;
    if (found && indented) block += line.substr(4) + "\n";
    if (found && !indented && !block.empty()) break;
    found = found || (line.size() >= marker.size() &&
                      line.compare(line.size() - marker.size(), marker.size(), marker) == 0);
  }
  return block;
}

TEST(SceneFile, TheDocumentedExampleGivesTheDocumentedMessages) {
  std::ifstream in(KEYFRAME_SOURCE_DIR "/docs/file-format.md", std::ios::binary);
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string bad = block_after(doc.str(), "## Scene files", "with one mistake a line,");
  const std::string messages = block_after(doc.str(), "## Scene files", "gives");
  ASSERT_NE(bad, "");
  ASSERT_NE(messages, "");
  std::string got;
  for (const std::string& error : errors_of(parse(bad))) got += error + "\n";
  EXPECT_EQ(got, messages);
}

TEST(IsSceneFile, WhenTheFirstWordOutsideCommentsIsObject) {
  EXPECT_TRUE(is_scene_file("object a a.key\n"));
  EXPECT_TRUE(is_scene_file("\xEF\xBB\xBF# a scene\r\n\r\n\t  object a a.key\r\n"));
  EXPECT_TRUE(is_scene_file("object"));
  EXPECT_TRUE(is_scene_file("object# a comment at once\n"));
  EXPECT_TRUE(is_scene_file("\n\robject\ta"));
  EXPECT_TRUE(is_scene_file("# t, x\nobject a a.key\n0, 0,0,0, 0,1,0, 0\n"));  // then an error
}

TEST(IsSceneFile, NotForKeyFilesOrAnythingElse) {
  EXPECT_FALSE(is_scene_file("0, 0,0,0, 0,1,0, 0\n"));
  EXPECT_FALSE(is_scene_file("# t, x, y, z, xa, ya, za, theta\n  -1.5 0 0 0 0 1 0 0\n"));
  EXPECT_FALSE(is_scene_file("# object a a.key\n0 0 0 0 0 1 0 0\n"));
  EXPECT_FALSE(is_scene_file(""));
  EXPECT_FALSE(is_scene_file("\xEF\xBB\xBF"));
  EXPECT_FALSE(is_scene_file("# only comments\n\n   \n"));
  EXPECT_FALSE(is_scene_file("objects a a.key\n"));
  EXPECT_FALSE(is_scene_file("Object a a.key\n"));
  EXPECT_FALSE(is_scene_file("object,a\n"));
  EXPECT_FALSE(is_scene_file("\"object\" a a.key\n"));
  EXPECT_FALSE(is_scene_file(std::string("\xFF\xFEo\0b\0j\0", 8)));
}

}  // namespace
}  // namespace keyframe

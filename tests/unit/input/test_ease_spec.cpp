// --ease SPEC's table:FILE (input/ease_spec.hpp): the one place the prefix is read.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "keyframe/input/ease_spec.hpp"

namespace keyframe {
namespace {

TEST(EaseTablePath, IsTheFileAfterThePrefixAsGiven) {
  EXPECT_EQ(ease_table_path("table:curves/ease.txt"),
            std::optional<std::string>("curves/ease.txt"));
  // The file's name may hold anything, a colon and spaces included.
  EXPECT_EQ(ease_table_path("table:a:b c.txt"), std::optional<std::string>("a:b c.txt"));
  EXPECT_EQ(ease_table_path("table:table:x"), std::optional<std::string>("table:x"));
  // An empty name is the reader's to refuse ("cannot open ''"), not a timing.
  EXPECT_EQ(ease_table_path("table:"), std::optional<std::string>(""));
}

TEST(EaseTablePath, IsNothingForAnyOtherSpec) {
  for (const char* spec : {"linear", "ease-in-out", "cubic-bezier(0.4, 0, 0.2, 1)", "table",
                           "tabl:x", "Table:x", " table:x", ""}) {
    EXPECT_EQ(ease_table_path(spec), std::nullopt) << spec;
  }
}

}  // namespace
}  // namespace keyframe

// A reload's report: the first error on standard error and the first few in the
// banner; a good reload's line with its first warning and how many more.
#include <gtest/gtest.h>

#include <string>

#include "keyframe/view/reload_report.hpp"

namespace keyframe::view {
namespace {

TEST(ReloadReport, AFailedReloadGivesItsFirstErrorAndItsFirstSixInTheBanner) {
  std::string messages;
  for (int i = 1; i <= 8; ++i) messages += "anim.key:" + std::to_string(i) + ":1: error: bad\n";
  const FailedReload failed = failed_reload(messages);
  EXPECT_EQ(failed.error_line, "anim.key:1:1: error: bad\n");
  std::string six;
  for (int i = 1; i <= 6; ++i) six += "anim.key:" + std::to_string(i) + ":1: error: bad\n";
  EXPECT_EQ(failed.banner, six);
}

TEST(ReloadReport, AFailedReloadWithNoMessageSaysItDidNotLoad) {
  const FailedReload failed = failed_reload("");
  EXPECT_EQ(failed.error_line, "keyframe: error: the animation did not load\n");
  EXPECT_EQ(failed.banner, failed.error_line);
}

TEST(ReloadReport, AGoodReloadIsOneLineWithItsFirstWarningAndHowManyMore) {
  EXPECT_EQ(reloaded_line("anim.key: 3 keys, 2 s", ""),
            "keyframe: reloaded anim.key: 3 keys, 2 s\n");
  EXPECT_EQ(reloaded_line("anim.key: 3 keys, 2 s", "anim.key:2:1: warning: close\n"),
            "keyframe: reloaded anim.key: 3 keys, 2 s; anim.key:2:1: warning: close\n");
  EXPECT_EQ(
      reloaded_line("anim.key: 3 keys, 2 s",
                    "anim.key:2:1: warning: close\nanim.key:3:1: warning: close\n"
                    "anim.key:4:1: warning: close\n"),
      "keyframe: reloaded anim.key: 3 keys, 2 s; anim.key:2:1: warning: close (and 2 more)\n");
}

}  // namespace
}  // namespace keyframe::view

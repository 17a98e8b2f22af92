// Reading input (base/input_file.hpp).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "keyframe/base/input_file.hpp"
#include "temp_folder.hpp"

namespace keyframe {
namespace {

using InputFile = test::TempFolderTest;

TEST_F(InputFile, RefusesADirectory) {
  try {
    read_input(dir_.string());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos);
  }
  EXPECT_THROW(read_input(path("does-not-exist")), std::runtime_error);
}

}  // namespace
}  // namespace keyframe

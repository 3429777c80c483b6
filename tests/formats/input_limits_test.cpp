#include "probebake/formats/input_limits.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "probebake/core/error.h"

namespace probebake {
namespace {

// Restores the default cap whatever a test set.
struct DefaultLimits {
  ~DefaultLimits() {
    SetMaxPixels(0);
    SetMaxTriangles(0);
  }
};

TEST(InputLimits, TheCapCountsEveryFaceAndComesFromTheFlagOrTheEnvironment) {
  DefaultLimits restore;
  SetMaxPixels(0);
  EXPECT_EQ(MaxPixels(), kDefaultMaxPixels);
  EXPECT_NO_THROW(CheckPixelCount("a.exr", 16384, 8192));  // 2^27 exactly: the largest lat-long
  EXPECT_THROW(CheckPixelCount("a.exr", 16384, 8193), Error);
  EXPECT_THROW(CheckPixelCount("a.exr", 4096, 4096, 9), Error);  // 6 faces fit, 9 do not
  EXPECT_NO_THROW(CheckPixelCount("a.exr", 4096, 4096, 6));
  EXPECT_THROW(CheckPixelCount("a.exr", 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu), Error);  // no overflow
  try {
    CheckPixelCount("sky.hdr", 36000, 18000);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "cannot read 'sky.hdr': the 36000x18000 image decodes to 648,000,000 texels, more than the limit of "
                 "134,217,728 (raise it with --max-pixels or PROBEBAKE_MAX_PIXELS)");
  }
  SetMaxPixels(1000);
  EXPECT_EQ(std::string(std::getenv("PROBEBAKE_MAX_PIXELS")), "1000");  // what the plugin and probebake-bake read
  EXPECT_THROW(CheckPixelCount("a.exr", 40, 26), Error);
  SetMaxPixels(0);
  setenv("PROBEBAKE_MAX_PIXELS", "5000", 1);
  EXPECT_EQ(MaxPixels(), 5000u);
  setenv("PROBEBAKE_MAX_PIXELS", "-3", 1);
  EXPECT_THROW(MaxPixels(), UsageError);
  setenv("PROBEBAKE_MAX_PIXELS", "12x", 1);
  EXPECT_THROW(MaxPixels(), UsageError);
  unsetenv("PROBEBAKE_MAX_PIXELS");
}

TEST(InputLimits, AFileMustHoldTheLeastItsHeaderNeeds) {
  EXPECT_NO_THROW(CheckFileHolds("a.ktx2", 1000, 1000, "the texture"));
  try {
    CheckFileHolds("a.ktx2", 999, 1000, "the texture");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "cannot read 'a.ktx2': the texture needs at least 1000 bytes, the file has only 999 (truncated, or a hostile header)");
  }
}

}  // namespace
}  // namespace probebake

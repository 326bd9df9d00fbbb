// "--size WxH" parsing and the size limits.
#include "render/render_size.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace garcia::render {
namespace {

TEST(RenderSize, ParsesWidthByHeight) {
  EXPECT_EQ(parse_image_size("1280x960"), (ImageSize{1280, 960}));
  EXPECT_EQ(parse_image_size("640X480"), (ImageSize{640, 480}));
  EXPECT_EQ(parse_image_size("160x120"), (ImageSize{kMinImageWidth, kMinImageHeight}));
}

TEST(RenderSize, RejectsMalformedAndOutOfRangeSizes) {
  for (const char* bad : {"", "x", "1280", "1280x", "x960", "12a0x960", "1280x960x3", " 1280x960",
                          "1280 x 960", "1280x960 "}) {
    try {
      parse_image_size(bad);
      ADD_FAILURE() << "'" << bad << "' accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("WIDTHxHEIGHT"), std::string::npos) << e.what();
    }
  }
  for (const char* bad : {"0x0", "-640x480", "640x-480", "100000x480", "159x120", "160x119",
                          "8193x100", "99999999999x10"}) {
    EXPECT_THROW(parse_image_size(bad), std::invalid_argument) << bad;
  }
  EXPECT_NO_THROW(validate_image_size({kMaxImageSide, kMaxImageSide}));
  EXPECT_THROW(validate_image_size({2048, 2048}, 1024), std::invalid_argument);
}

}  // namespace
}  // namespace garcia::render

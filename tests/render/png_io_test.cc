// PNG round trips through libpng, row order, and clear errors for bad files.
#include "render/png_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace garcia::render {
namespace {

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("garcia_png_" + std::to_string(::getpid()) + "_" + name);
}

TEST(PngIo, RoundTripKeepsEveryPixelAndTheTopRowFirst) {
  Image img;
  img.width = 7;  // odd width: rows are not 4-byte aligned
  img.height = 5;
  img.rgb.resize(7 * 5 * 3);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 7; ++x) {
      const std::size_t i = static_cast<std::size_t>((y * 7 + x) * 3);
      img.rgb[i] = static_cast<std::uint8_t>(x * 30);
      img.rgb[i + 1] = static_cast<std::uint8_t>(y * 50);
      img.rgb[i + 2] = static_cast<std::uint8_t>(200);
    }
  }
  const auto path = temp_file("rt.png");
  write_png(path.string(), img);
  // The file starts with the PNG signature.
  std::ifstream in(path, std::ios::binary);
  char sig[8];
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  const Image back = read_png(path.string());
  std::filesystem::remove(path);
  EXPECT_TRUE(back == img);
  EXPECT_EQ(back.at(0, 0), (Rgb8{0, 0, 200}));      // top-left
  EXPECT_EQ(back.at(6, 4), (Rgb8{180, 200, 200}));  // bottom-right
}

TEST(PngIo, ErrorsNameTheFile) {
  Image img;
  img.width = 2;
  img.height = 2;
  img.rgb.assign(12, 0);
  try {
    write_png("/nonexistent-dir/x.png", img);
    FAIL() << "wrote into a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.png"), std::string::npos);
  }
  img.rgb.resize(5);
  EXPECT_THROW(write_png(temp_file("bad.png").string(), img), std::invalid_argument);

  const auto junk = temp_file("junk.png");
  std::ofstream(junk) << "not a png";
  EXPECT_THROW(read_png(junk.string()), std::runtime_error);
  std::filesystem::remove(junk);
  EXPECT_THROW(read_png(temp_file("missing.png").string()), std::runtime_error);
}

}  // namespace
}  // namespace garcia::render

#include "agents/map_drawing.h"

#include <gtest/gtest.h>

namespace garcia::agents {
namespace {

TEST(MapDrawing, Figure16Layout) {
  std::string got = draw_map(3, 4, {{0, 1}, {2, 3}, {9999, 9999}}, {{1, 2}, {2, 3}});
  std::string want =
      "\nMap Size: 3 X 4\n"
      "------------\n"
      "     0  1  2  3\n"
      "  0|  |r0|  |  |\n"
      "   -------------\n"
      "  1|  |  |t0|  |\n"
      "   -------------\n"
      "  2|  |  |  |t1|\n"  // a target wins the cell it shares with a robot
      "   -------------\n";
  EXPECT_EQ(got, want);
}

TEST(MapDrawing, NoMap) {
  EXPECT_NE(draw_map(0, 0, {}, {}).find("No valid map exists"), std::string::npos);
}

}  // namespace
}  // namespace garcia::agents

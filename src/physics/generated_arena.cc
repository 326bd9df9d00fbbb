#include "physics/generated_arena.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <stdexcept>

namespace garcia {

namespace {

constexpr double kSquare = 0.5;      // cell edge, metres (the thesis's squareSize)
constexpr double kWallHalf = 0.025;  // wall half thickness, metres
constexpr double kWallHalfZ = 0.15;  // wall half height, metres

// A whole number of decimal digits only (no sign, no spaces), else nullopt.
std::optional<int> digits(const std::string& s) {
  if (s.empty() || s.size() > 6) return std::nullopt;
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s[0] == '+' || s[0] == '-') {
    return std::nullopt;
  }
  return v;
}

std::string box(const char* name, double x, double y, double hx, double hy) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "    <geom name=\"%s\" type=\"box\" pos=\"%.4f %.4f %.4f\" size=\"%.4f %.4f %.4f\" "
                "material=\"arena_wall\"/>\n",
                name, x, y, kWallHalfZ, hx, hy, kWallHalfZ);
  return buf;
}

}  // namespace

std::optional<GeneratedArenaSize> generated_arena_size(const std::string& name) {
  const std::string prefix = "open-";
  if (name.rfind(prefix, 0) != 0) return std::nullopt;
  const std::string rest = name.substr(prefix.size());
  const auto x = rest.find('x');
  if (x == std::string::npos) return std::nullopt;
  const auto rows = digits(rest.substr(0, x));
  const auto cols = digits(rest.substr(x + 1));
  if (!rows || !cols) return std::nullopt;
  if (*rows < 1 || *cols < 1 || *rows > kMaxGeneratedSide || *cols > kMaxGeneratedSide) {
    throw std::invalid_argument("arena '" + name + "': a generated open-RxC arena has 1.." +
                                std::to_string(kMaxGeneratedSide) +
                                " rows and columns (the protocol's MAP limit)");
  }
  return GeneratedArenaSize{*rows, *cols};
}

maps::GridSpec generated_arena_grid(const GeneratedArenaSize& size) {
  maps::GridSpec g;
  g.rows = size.rows;
  g.cols = size.cols;
  g.square = kSquare;
  g.origin_x = -g.width() / 2;
  g.origin_y = g.height() / 2;
  g.surface_z = 0;
  return g;
}

std::string generated_arena_xml(const GeneratedArenaSize& size) {
  const maps::GridSpec g = generated_arena_grid(size);
  const double w = g.width(), h = g.height();
  const double x0 = g.origin_x, y0 = g.origin_y;  // north-west corner of cell (0, 0)
  char head[512];
  std::snprintf(head, sizeof head,
                "<mujoco model=\"open-%dx%d\">\n"
                "  <custom>\n"
                "    <numeric name=\"garcia_grid\" data=\"%d %d %.4f %.4f %.4f 0\"/>\n"
                "  </custom>\n",
                size.rows, size.cols, size.rows, size.cols, kSquare, x0, y0);
  std::string xml = head;
  xml +=
      "  <visual>\n"
      "    <headlight ambient=\"0.45 0.45 0.45\" diffuse=\"0.5 0.5 0.5\" specular=\"0.1 0.1 "
      "0.1\"/>\n"
      "    <map znear=\"0.01\"/>\n"
      "  </visual>\n"
      "  <asset>\n"
      "    <material name=\"arena_floor\" rgba=\"0.78 0.78 0.74 1\"/>\n"
      "    <material name=\"arena_wall\" rgba=\"0.45 0.50 0.60 1\"/>\n"
      "  </asset>\n"
      "  <worldbody>\n";
  char light[256];
  std::snprintf(light, sizeof light,
                "    <light name=\"sun\" directional=\"true\" pos=\"0 0 %.1f\" dir=\"0 0 -1\" "
                "diffuse=\"0.5 0.5 0.5\"/>\n",
                std::max(w, h) + 5.0);
  xml += light;
  char floor[256];
  std::snprintf(floor, sizeof floor,
                "    <geom name=\"floor\" type=\"plane\" pos=\"0 0 0\" size=\"%.4f %.4f 0.1\" "
                "contype=\"1\" conaffinity=\"3\" material=\"arena_floor\"/>\n",
                w / 2 + 1.0, h / 2 + 1.0);
  xml += floor;
  xml += box("wall_north", 0, y0 + kWallHalf, w / 2 + 2 * kWallHalf, kWallHalf);
  xml += box("wall_south", 0, -y0 - kWallHalf, w / 2 + 2 * kWallHalf, kWallHalf);
  xml += box("wall_west", x0 - kWallHalf, 0, kWallHalf, h / 2);
  xml += box("wall_east", -x0 + kWallHalf, 0, kWallHalf, h / 2);
  xml += "  </worldbody>\n</mujoco>\n";
  return xml;
}

}  // namespace garcia

#include "render/robot_colours.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace garcia::render {
namespace {

using Lab = std::array<double, 3>;  // L*, a*, b*

double to_linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double from_linear(double c) {
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

Lab to_lab(Rgb8 c) {
  const double r = to_linear(c[0] / 255.0), g = to_linear(c[1] / 255.0),
               b = to_linear(c[2] / 255.0);
  const double x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
  const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const double z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  auto f = [](double t) {
    return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0;
  };
  return {116.0 * f(y) - 16.0, 500.0 * (f(x) - f(y)), 200.0 * (f(y) - f(z))};
}

// The sRGB colour of CIE LCh (L, chroma, hue in degrees), or nothing outside the gamut.
bool from_lch(double l, double chroma, double hue_deg, Rgb8* out) {
  const double h = hue_deg * std::acos(-1.0) / 180.0;
  const double a = chroma * std::cos(h), bb = chroma * std::sin(h);
  const double fy = (l + 16.0) / 116.0, fx = fy + a / 500.0, fz = fy - bb / 200.0;
  auto inv = [](double t) {
    return t > 6.0 / 29.0 ? t * t * t : (116.0 * t - 16.0) / (24389.0 / 27.0);
  };
  const double x = 0.95047 * inv(fx), y = inv(fy), z = 1.08883 * inv(fz);
  const std::array<double, 3> rgb = {3.2406 * x - 1.5372 * y - 0.4986 * z,
                                     -0.9689 * x + 1.8758 * y + 0.0415 * z,
                                     0.0557 * x - 0.2040 * y + 1.0570 * z};
  for (int k = 0; k < 3; ++k) {
    if (rgb[k] < 0.0 || rgb[k] > 1.0) return false;
  }
  for (int k = 0; k < 3; ++k) {
    (*out)[k] = static_cast<std::uint8_t>(std::lround(255.0 * from_linear(rgb[k])));
  }
  return true;
}

// Pool colour k: hue k golden angles on, lightness cycling 45/70/58 (alternating dark and
// light), the largest chroma (up to 75) sRGB holds there; a hue that holds less than chroma 25
// at its lightness (cyan when dark) moves to 58, where every hue holds more. Chroma 25 and up
// keeps it off the renderer's greys.
Rgb8 pool_colour(int k) {
  static constexpr std::array<double, 3> kLightness = {45.0, 70.0, 58.0};
  const double hue = std::fmod(25.0 + 137.50776 * k, 360.0);
  Rgb8 c{0, 0, 0};
  for (double l : {kLightness[static_cast<std::size_t>(k % 3)], 58.0}) {
    for (double chroma = 75.0; chroma >= 25.0; chroma -= 1.0) {
      if (from_lch(l, chroma, hue, &c)) return c;
    }
  }
  from_lch(58.0, 25.0, hue, &c);  // not reached: L* 58 holds chroma 25 at every hue
  return c;
}

}  // namespace

double delta_e76(Rgb8 a, Rgb8 b) {
  const Lab p = to_lab(a), q = to_lab(b);
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                   (p[2] - q[2]) * (p[2] - q[2]));
}

std::vector<std::vector<int>> colour_neighbours(const PathScene& scene) {
  const std::size_t n = scene.robots.size();
  const double reach = kNeighbourSquares * scene.grid.square;
  std::vector<std::vector<int>> adj(n);
  auto near = [reach](const PoseSample& a, const PoseSample& b) {
    return std::hypot(a.x - b.x, a.y - b.y) <= reach;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<PoseSample>& a = scene.robots[i].samples;
    for (std::size_t j = i + 1; j < n; ++j) {
      const std::vector<PoseSample>& b = scene.robots[j].samples;
      bool close = j == i + 1;
      if (!close && !a.empty() && !b.empty()) {
        close = near(a.front(), b.front()) || near(a.back(), b.back()) ||
                near(a.front(), b.back()) || near(a.back(), b.front());
      }
      if (close) {
        adj[i].push_back(static_cast<int>(j));
        adj[j].push_back(static_cast<int>(i));
      }
    }
  }
  return adj;
}

std::vector<Rgb8> robot_colours(const PathScene& scene) {
  const std::size_t n = scene.robots.size();
  std::vector<Rgb8> out(n);
  if (n <= kPaletteTeam) {
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = scene.robots[i].color.value_or(palette_color(static_cast<int>(i)));
    }
    return out;
  }
  const std::size_t pool_size = std::max<std::size_t>(n + n / 2, 48);  // a choice to the last
  std::vector<Rgb8> pool(pool_size);
  for (std::size_t k = 0; k < pool_size; ++k) pool[k] = pool_colour(static_cast<int>(k));
  std::vector<char> used(pool_size, 0), done(n, 0);
  const std::vector<std::vector<int>> adj = colour_neighbours(scene);
  for (std::size_t i = 0; i < n; ++i) {  // robots with a colour of their own keep it
    if (scene.robots[i].color) out[i] = *scene.robots[i].color, done[i] = 1;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (done[i]) continue;
    std::size_t best = 0;
    double best_gap = -1.0;
    for (std::size_t k = 0; k < pool_size; ++k) {
      if (used[k]) continue;
      double gap = std::numeric_limits<double>::infinity();
      for (int j : adj[i]) {
        if (done[static_cast<std::size_t>(j)]) {
          gap = std::min(gap, delta_e76(pool[k], out[static_cast<std::size_t>(j)]));
        }
      }
      if (gap > best_gap + 1e-9) best = k, best_gap = gap;
      if (std::isinf(gap)) break;  // no coloured neighbour: the first free colour
    }
    out[i] = pool[best];
    used[best] = 1;
    done[i] = 1;
  }
  return out;
}

}  // namespace garcia::render

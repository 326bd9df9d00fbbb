#include "render/path_scene.h"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace garcia::render {
namespace {

std::string where_robot(std::size_t i, const RobotTrack& r) {
  return "robots[" + std::to_string(i) + "] ('" + r.name + "')";
}

Rgb8 hsv(double h_deg, double s, double v) {
  const double c = v * s;
  const double hp = std::fmod(h_deg, 360.0) / 60.0;
  const double x = c * (1.0 - std::fabs(std::fmod(hp, 2.0) - 1.0));
  double r = 0, g = 0, b = 0;
  if (hp < 1) {
    r = c, g = x;
  } else if (hp < 2) {
    r = x, g = c;
  } else if (hp < 3) {
    g = c, b = x;
  } else if (hp < 4) {
    g = x, b = c;
  } else if (hp < 5) {
    r = x, b = c;
  } else {
    r = c, b = x;
  }
  const double m = v - c;
  auto q = [m](double k) { return static_cast<std::uint8_t>(std::lround((k + m) * 255.0)); };
  return {q(r), q(g), q(b)};
}

}  // namespace

Rgb8 palette_color(int i) {
  static constexpr std::array<Rgb8, 10> kBase = {{{228, 26, 28},
                                                  {31, 120, 220},
                                                  {40, 170, 60},
                                                  {150, 70, 170},
                                                  {255, 130, 0},
                                                  {0, 180, 190},
                                                  {235, 80, 170},
                                                  {150, 95, 40},
                                                  {185, 185, 0},
                                                  {100, 60, 230}}};
  if (i >= 0 && i < static_cast<int>(kBase.size())) return kBase[static_cast<std::size_t>(i)];
  // Golden-angle hue steps keep consecutive colours far apart; saturation and value stay
  // high so no generated colour comes near the greys and near-black of grid, targets, text.
  const int k = i < 0 ? -i : i;
  return hsv(17.0 + 137.50776 * k, k % 2 ? 0.9 : 0.7, k % 3 ? 0.9 : 0.75);
}

std::vector<PoseSample> track_until(const RobotTrack& track, double until) {
  std::vector<PoseSample> out;
  for (std::size_t k = 0; k < track.samples.size(); ++k) {
    const PoseSample& p = track.samples[k];
    if (p.t <= until) {
      out.push_back(p);
      continue;
    }
    if (k > 0 && track.samples[k - 1].t < until) {
      const PoseSample& a = track.samples[k - 1];
      const double f = (until - a.t) / (p.t - a.t);  // p.t > until > a.t, so 0 < f < 1
      const double dyaw = std::remainder(p.yaw - a.yaw, 2.0 * std::numbers::pi);
      out.push_back({until, a.x + f * (p.x - a.x), a.y + f * (p.y - a.y), a.yaw + f * dyaw});
    }
    break;
  }
  return out;
}

void validate_scene(const PathScene& s) {
  const maps::GridSpec& g = s.grid;
  if (g.rows <= 0 || g.cols <= 0) {
    throw std::invalid_argument("render: grid.rows and grid.cols must be positive (got " +
                                std::to_string(g.rows) + "x" + std::to_string(g.cols) + ")");
  }
  if (!(g.square > 0.0) || !std::isfinite(g.square)) {
    throw std::invalid_argument("render: grid.square must be a positive length in metres (got " +
                                std::to_string(g.square) + ")");
  }
  if (!std::isfinite(g.origin_x) || !std::isfinite(g.origin_y) || !std::isfinite(g.surface_z)) {
    throw std::invalid_argument("render: grid.origin_x, origin_y and surface_z must be finite");
  }
  for (std::size_t i = 0; i < s.targets.size(); ++i) {
    const TargetMark& t = s.targets[i];
    if (t.row < 0 || t.row >= g.rows || t.col < 0 || t.col >= g.cols) {
      throw std::invalid_argument("render: targets[" + std::to_string(i) + "] at cell (" +
                                  std::to_string(t.row) + ", " + std::to_string(t.col) +
                                  ") lies outside the " + std::to_string(g.rows) + "x" +
                                  std::to_string(g.cols) + " grid");
    }
    const std::string where = "render: targets[" + std::to_string(i) + "]";
    if (!std::isfinite(t.appear_s) || (t.served_s && !std::isfinite(*t.served_s)) ||
        (t.cancelled_s && !std::isfinite(*t.cancelled_s))) {
      throw std::invalid_argument(where +
                                  " has a time (appear_s, served_s or cancelled_s) that "
                                  "is not finite");
    }
    if (t.served_s &&
        (t.served_by < 0 || static_cast<std::size_t>(t.served_by) >= s.robots.size())) {
      throw std::invalid_argument(where + ".served_by: " + std::to_string(t.served_by) +
                                  " is not a robot index (0.." +
                                  std::to_string(static_cast<long>(s.robots.size()) - 1) + ")");
    }
  }
  for (std::size_t i = 0; i < s.blocked.size(); ++i) {
    const BlockedCell& b = s.blocked[i];
    if (b.row < 0 || b.row >= g.rows || b.col < 0 || b.col >= g.cols) {
      throw std::invalid_argument("render: blocked[" + std::to_string(i) + "] at cell (" +
                                  std::to_string(b.row) + ", " + std::to_string(b.col) +
                                  ") lies outside the " + std::to_string(g.rows) + "x" +
                                  std::to_string(g.cols) + " grid");
    }
  }
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RobotTrack& r = s.robots[i];
    for (std::size_t k = 0; k < r.samples.size(); ++k) {
      const PoseSample& p = r.samples[k];
      if (!std::isfinite(p.t) || !std::isfinite(p.x) || !std::isfinite(p.y) ||
          !std::isfinite(p.yaw)) {
        throw std::invalid_argument("render: " + where_robot(i, r) + " sample " +
                                    std::to_string(k) + " is not finite");
      }
      if (k > 0 && p.t < r.samples[k - 1].t) {
        throw std::invalid_argument("render: " + where_robot(i, r) + " sample " +
                                    std::to_string(k) +
                                    " goes back in time (t=" + std::to_string(p.t) + " after " +
                                    std::to_string(r.samples[k - 1].t) + ")");
      }
    }
    for (std::size_t k = 0; k < r.failures.size(); ++k) {
      const Failure& f = r.failures[k];
      const std::string where =
          "render: " + where_robot(i, r) + " failures[" + std::to_string(k) + "]";
      if (!std::isfinite(f.at_s) || std::isnan(f.recovered_s) || !(f.recovered_s > f.at_s)) {
        throw std::invalid_argument(where + ": at_s must be finite and recovered_s after it (got " +
                                    std::to_string(f.at_s) + ", " + std::to_string(f.recovered_s) +
                                    ")");
      }
      if (k > 0 && f.at_s < r.failures[k - 1].recovered_s) {
        throw std::invalid_argument(where + " fails at " + std::to_string(f.at_s) +
                                    " before the failure before it recovered");
      }
    }
  }
}

}  // namespace garcia::render

#include "render/path_overlay.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "render/hatching.h"

namespace garcia::render {
namespace {

constexpr Rgb8 kOutline{30, 30, 30};  // dark rim around markers
constexpr Rgb8 kKey{120, 120, 120};   // legend key symbols (start, end, target)
const char* const kLegendTitle = "Robots";

struct Marks {
  double w;        // path width
  double outline;  // marker rim
};

Marks marks_for(const RenderOptions& opts) {
  const double w = path_width_px(opts);
  return {w, std::max(1.0, std::round(w / 3.0))};
}

// The label of target i.
std::string target_label(const PathScene& s, std::size_t i) {
  return s.targets[i].label.empty() ? std::to_string(i) : s.targets[i].label;
}

// Pixel points of a track up to `until`, dropping points closer than half a pixel to the
// previous kept one (the last point is always kept).
std::vector<PixelPoint> pixel_path(const std::vector<PoseSample>& pose, const ViewMapping& v) {
  std::vector<PixelPoint> out;
  for (std::size_t k = 0; k < pose.size(); ++k) {
    const PixelPoint p = v.world_to_pixel(pose[k].x, pose[k].y);
    if (!out.empty() && k + 1 < pose.size() &&
        std::hypot(p.u - out.back().u, p.v - out.back().v) < 0.5) {
      continue;
    }
    out.push_back(p);
  }
  return out;
}

// Arrow head at c pointing along yaw (world, counter-clockwise from East), scaled by k.
std::array<PixelPoint, 3> arrow(PixelPoint c, double yaw, double len, double k) {
  const double du = std::cos(yaw), dv = -std::sin(yaw);  // pixel rows grow South
  const double pu = -dv, pv = du;
  const double L = len * k, half = 0.62 * len * k;
  return {PixelPoint{c.u + 0.6 * L * du, c.v + 0.6 * L * dv},
          PixelPoint{c.u - 0.4 * L * du + half * pu, c.v - 0.4 * L * dv + half * pv},
          PixelPoint{c.u - 0.4 * L * du - half * pu, c.v - 0.4 * L * dv - half * pv}};
}

void start_marker(const OverlayPainter& p, PixelPoint c, Rgb8 col, const Marks& m) {
  const double r = 1.8 * m.w;
  p.color(kOutline);
  p.fill_disc(c, r + m.outline);
  p.color(col);
  p.fill_disc(c, r);
}

void end_marker(const OverlayPainter& p, PixelPoint c, double yaw, Rgb8 col, const Marks& m) {
  const double len = 4.0 * m.w;
  p.color(kOutline);
  const auto outer = arrow(c, yaw, len, 1.0 + 3.0 * m.outline / len);
  p.fill_convex(outer);
  p.color(col);
  const auto inner = arrow(c, yaw, len, 1.0);
  p.fill_convex(inner);
}

}  // namespace

double path_width_px(const RenderOptions& opts) {
  if (opts.path_width_px > 0.0) return opts.path_width_px;
  return std::max(3.0, std::round(std::min(opts.size.width, opts.size.height) / 240.0));
}

int legend_width_px(const PathScene& scene, const MjText& text, const RenderOptions& opts) {
  if (!opts.legend) return 0;
  const int h = text.height();
  int widest = text.width(kLegendTitle);
  for (const RobotTrack& r : scene.robots) widest = std::max(widest, text.width(r.name));
  for (const char* k : {"start", "end", "target"}) widest = std::max(widest, text.width(k));
  if (!scene.blocked.empty()) widest = std::max(widest, text.width("blocked"));
  return h + h + h / 2 + widest + h;  // pad, swatch, gap, text, pad
}

int title_height_px(const PathScene& scene, const MjText& text) {
  return scene.title.empty() && !scene.show_clock ? 0 : 2 * text.height();
}

double grid_margin_px(const MjText& text, const RenderOptions& opts) {
  const double numbers = opts.grid_numbers ? 1.6 * text.height() : 0.0;
  return std::max(numbers, 3.0 * path_width_px(opts));
}

ViewLayout overlay_layout(const PathScene& scene, const MjText& text, const RenderOptions& opts) {
  return compute_layout(opts.size, scene.grid, legend_width_px(scene, text, opts),
                        title_height_px(scene, text), grid_margin_px(text, opts));
}

std::vector<PixelRect> draw_overlays(const PathScene& scene, double until, const ViewLayout& layout,
                                     const RenderOptions& opts, const OverlayPainter& p,
                                     const MjText& text) {
  const GridSpec& g = scene.grid;
  const ViewMapping& v = layout.view;
  const Marks m = marks_for(opts);
  const double ppm = v.pixels_per_metre;
  p.begin();

  const PixelPoint nw = v.world_to_pixel(g.origin_x, g.origin_y);
  const PixelPoint se = v.world_to_pixel(g.origin_x + g.width(), g.origin_y - g.height());
  const double lw = std::max(1.0, std::round(m.w / 3.0));

  // Blocked cells: hatched over the floor, under the grid lines and everything else.
  const double cell_px = g.square * ppm;
  p.color(opts.hatch);
  for (const BlockedCell& b : scene.blocked) {
    const double u0 = nw.u + b.col * cell_px, v0 = nw.v + b.row * cell_px;
    hatch_rect(p, u0, v0, u0 + cell_px, v0 + cell_px, hatch_spacing_px(cell_px),
               hatch_width_px(cell_px));
  }

  // Grid: cell borders, the outline twice as thick.
  p.color(opts.grid_line);
  for (int c = 0; c <= g.cols; ++c) {
    const double u = nw.u + c * g.square * ppm;
    const double half = (c == 0 || c == g.cols) ? lw : lw / 2.0;
    p.fill_rect(u - half, nw.v - lw, u + half, se.v + lw);
  }
  for (int r = 0; r <= g.rows; ++r) {
    const double vv = nw.v + r * g.square * ppm;
    const double half = (r == 0 || r == g.rows) ? lw : lw / 2.0;
    p.fill_rect(nw.u - lw, vv - half, se.u + lw, vv + half);
  }

  // Target rings.
  const double ring_out = std::max(3.0 * m.w, 0.32 * g.square * ppm);
  const double ring_in = ring_out - std::max(2.0, 0.6 * m.w);
  p.color(opts.target);
  for (const TargetMark& t : scene.targets) {
    p.ring(v.world_to_pixel(g.cell_center_x(t.col), g.cell_center_y(t.row)), ring_in, ring_out);
  }

  // Paths, then their markers on top of every path.
  std::vector<std::vector<PoseSample>> shown(scene.robots.size());
  for (std::size_t i = 0; i < scene.robots.size(); ++i) {
    const RobotTrack& r = scene.robots[i];
    shown[i] = track_until(r, until);
    p.color(r.color.value_or(palette_color(static_cast<int>(i))));
    p.polyline(pixel_path(shown[i], v), m.w);
  }
  for (std::size_t i = 0; i < scene.robots.size(); ++i) {
    if (shown[i].empty()) continue;
    const Rgb8 col = scene.robots[i].color.value_or(palette_color(static_cast<int>(i)));
    const PoseSample& a = shown[i].front();
    const PoseSample& b = shown[i].back();
    start_marker(p, v.world_to_pixel(a.x, a.y), col, m);
    end_marker(p, v.world_to_pixel(b.x, b.y), b.yaw, col, m);
  }

  // Target label boxes (upper right of each ring).
  const int th = text.height();
  const double pad = std::max(1.0, th / 8.0);
  std::vector<PixelPoint> label_at(scene.targets.size());
  for (std::size_t i = 0; i < scene.targets.size(); ++i) {
    const TargetMark& t = scene.targets[i];
    const PixelPoint c = v.world_to_pixel(g.cell_center_x(t.col), g.cell_center_y(t.row));
    label_at[i] = {c.u + 0.72 * ring_out, c.v - 0.72 * ring_out - th};
    p.color(opts.panel);
    p.fill_rect(label_at[i].u - pad, label_at[i].v - pad,
                label_at[i].u + text.width(target_label(scene, i)) + pad, label_at[i].v + th + pad);
  }

  // Legend panel, swatches and key symbols.
  std::vector<PixelRect> swatches(scene.robots.size());
  const PixelRect& L = layout.legend;
  const double row_h = 1.5 * th;
  const double lx = L.x + th;            // swatch column
  const double tx = lx + th + th / 2.0;  // text column
  const double ly0 = L.y + th;           // title row top
  auto row_top = [&](std::size_t k) { return ly0 + (k + 1) * row_h; };
  // Rows that fit under the legend title; a team too large for them shows its first robots and
  // a row "and N more" (the paths are all drawn; only their legend entries are left out).
  const std::size_t slots = L.height > 0
                                ? static_cast<std::size_t>(std::max(
                                      0.0, std::floor((L.y + L.height - 1.5 * th - ly0) / row_h)))
                                : 0;
  const std::size_t n_robots = scene.robots.size();
  const std::size_t n_keys = scene.blocked.empty() ? 3 : 4;  // start, end, target[, blocked]
  const bool overflow = n_robots + n_keys + 1 > slots && slots >= n_keys + 2;
  const std::size_t listed = overflow ? slots - n_keys - 2 : n_robots;
  const std::size_t key_row = listed + (overflow ? 1 : 0) + 1;
  if (L.width > 0) {
    p.color(opts.panel);
    p.fill_rect(L.x, L.y, L.x + L.width, L.y + L.height);
    p.color(opts.grid_line);
    p.fill_rect(L.x, L.y, L.x + lw, L.y + L.height);
    for (std::size_t i = 0; i < listed; ++i) {
      const PixelRect sw{static_cast<int>(std::lround(lx)),
                         static_cast<int>(std::lround(row_top(i))), th, th};
      swatches[i] = sw;
      p.color(kOutline);
      p.fill_rect(sw.x - 1, sw.y - 1, sw.x + sw.width + 1, sw.y + sw.height + 1);
      p.color(scene.robots[i].color.value_or(palette_color(static_cast<int>(i))));
      p.fill_rect(sw.x, sw.y, sw.x + sw.width, sw.y + sw.height);
    }
    const PixelPoint k0{lx + th / 2.0, row_top(key_row) + th / 2.0};
    p.color(kKey);
    p.fill_disc(k0, th / 3.0);
    const auto head = arrow({k0.u, k0.v + row_h}, 0.0, 0.8 * th, 1.0);
    p.fill_convex(head);
    p.ring({k0.u, k0.v + 2 * row_h}, th / 2.0 - std::max(1.5, th / 8.0), th / 2.0);
    if (n_keys == 4) {  // a hatched square, with the cells' own line spacing where it fits
      const double kv = row_top(key_row + 3);
      p.color(kOutline);
      p.fill_rect(lx - 1, kv - 1, lx + th + 1, kv + th + 1);
      p.color(opts.panel);
      p.fill_rect(lx, kv, lx + th, kv + th);
      p.color(opts.hatch);
      hatch_rect(p, lx, kv, lx + th, kv + th, std::min(hatch_spacing_px(cell_px), th / 3.0),
                 hatch_width_px(cell_px));
    }
  }

  // Text last: MuJoCo's text call changes the GL state the shapes above rely on.
  for (std::size_t i = 0; i < scene.targets.size(); ++i) {
    text.draw(target_label(scene, i), label_at[i].u, label_at[i].v, opts.text);
  }
  if (opts.grid_numbers) {
    // Label every step-th row and column when the labels would overlap (a 40-column map at
    // 640 px): a step that leaves each label its own cell span, plus a little air.
    const double widest = text.width(std::to_string(std::max(g.rows, g.cols) - 1));
    const int col_step = std::max(1, static_cast<int>(std::ceil((widest + th / 2.0) / cell_px)));
    const int row_step = std::max(1, static_cast<int>(std::ceil(1.2 * th / cell_px)));
    for (int c = 0; c < g.cols; c += col_step) {
      const std::string s = std::to_string(c);
      const double u = nw.u + (c + 0.5) * g.square * ppm - text.width(s) / 2.0;
      text.draw(s, u, nw.v - lw - 1.3 * th, opts.text);
    }
    for (int r = 0; r < g.rows; r += row_step) {
      const std::string s = std::to_string(r);
      const double vv = nw.v + (r + 0.5) * g.square * ppm - th / 2.0;
      text.draw(s, nw.u - lw - th / 3.0 - text.width(s), vv, opts.text);
    }
  }
  {
    const PixelRect& T = layout.title;
    const double tv = T.y + (T.height - th) / 2.0;
    int clock_w = 0;
    if (scene.show_clock && T.height > 0 && std::isfinite(until)) {
      char clock[48];
      std::snprintf(clock, sizeof clock, "t = %.1f s", until);
      clock_w = text.width(clock) + th;
      text.draw(clock, T.x + T.width - th - text.width(clock), tv, opts.text);
    }
    if (!scene.title.empty() && T.height > 0) {
      text.draw(text.fit(scene.title, T.width - 2 * th - clock_w), th, tv, opts.text);
    }
  }
  if (L.width > 0) {
    const int tw = static_cast<int>(L.x + L.width - tx) - th / 2;
    text.draw(kLegendTitle, lx, ly0, opts.text);
    for (std::size_t i = 0; i < listed; ++i) {
      text.draw(text.fit(scene.robots[i].name, tw), tx, row_top(i), opts.text);
    }
    if (overflow) {
      text.draw(text.fit("and " + std::to_string(n_robots - listed) + " more", tw), lx,
                row_top(listed), opts.text);
    }
    const char* keys[] = {"start", "end", "target", "blocked"};
    for (std::size_t k = 0; k < n_keys; ++k) {
      text.draw(keys[k], tx, row_top(key_row + k), opts.text);
    }
  }
  return swatches;
}

}  // namespace garcia::render

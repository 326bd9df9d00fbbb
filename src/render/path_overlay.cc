#include "render/path_overlay.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "render/hatching.h"
#include "render/target_marks.h"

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

// The name of target i.
std::string target_label(const PathScene& s, std::size_t i) {
  return s.targets[i].label.empty() ? std::to_string(i) : s.targets[i].label;
}

// A label box in pixels (left, top, right, bottom), padding included.
struct Box {
  double u0, v0, u1, v1;
  bool overlaps(const Box& o) const { return u0 < o.u1 && o.u0 < u1 && v0 < o.v1 && o.v0 < v1; }
};

// Top-left corner of the text box (width x th, `pad` around it) of a label beside a ring at c:
// upper right, upper left, lower right, lower left at `off` from the centre, the first inside
// [0, right] x [0, bottom] that overlaps no box in `placed` (else the first inside, else upper
// right).
PixelPoint place_label(PixelPoint c, double off, double width, double th, double pad, double right,
                       double bottom, const std::vector<Box>& placed) {
  const std::array<PixelPoint, 4> at = {{{c.u + off, c.v - off - th},
                                         {c.u - off - width, c.v - off - th},
                                         {c.u + off, c.v + off},
                                         {c.u - off - width, c.v + off}}};
  auto box = [&](PixelPoint q) {
    return Box{q.u - pad, q.v - pad, q.u + width + pad, q.v + th + pad};
  };
  auto inside = [&](const Box& b) {
    return b.u0 >= 0 && b.v0 >= 0 && b.u1 <= right && b.v1 <= bottom;
  };
  for (const PixelPoint& q : at) {
    const Box b = box(q);
    if (inside(b) &&
        std::none_of(placed.begin(), placed.end(), [&](const Box& o) { return o.overlaps(b); })) {
      return q;
    }
  }
  for (const PixelPoint& q : at) {
    if (inside(box(q))) return q;
  }
  return at[0];
}

// The legend's key rows: what each symbol means, only those the scene uses beyond the first
// three (a scene without a mission's verdicts keeps start, end, target[, blocked]).
enum class Key { kStart, kEnd, kTarget, kServed, kOpen, kCancelled, kFailed, kBlocked };

std::vector<Key> legend_keys(const PathScene& s) {
  bool plain = s.targets.empty(), judged = false, cancelled = false, failed = false;
  for (const TargetMark& t : s.targets) {
    plain |= !t.judged;
    judged |= t.judged;
    cancelled |= t.judged && t.cancelled_s.has_value() && !t.served_s;
  }
  for (const RobotTrack& r : s.robots) failed |= !r.failures.empty();
  std::vector<Key> keys = {Key::kStart, Key::kEnd};
  if (plain) keys.push_back(Key::kTarget);
  if (judged) keys.insert(keys.end(), {Key::kServed, Key::kOpen});
  if (cancelled) keys.push_back(Key::kCancelled);
  if (failed) keys.push_back(Key::kFailed);
  if (!s.blocked.empty()) keys.push_back(Key::kBlocked);
  return keys;
}

const char* key_text(Key k) {
  static const char* const kText[] = {"start", "end",       "target", "served",
                                      "open",  "cancelled", "failed", "blocked"};
  return kText[static_cast<int>(k)];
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
  for (Key k : legend_keys(scene)) widest = std::max(widest, text.width(key_text(k)));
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

namespace {

// What every step of draw_overlays shares: the scene at `until`, the view and the sizes.
struct Frame {
  Frame(const PathScene& s, double t, const ViewLayout& l, const RenderOptions& o,
        const OverlayPainter& painter, const MjText& mj_text)
      : scene(s), until(t), layout(l), opts(o), p(painter), text(mj_text) {}

  const PathScene& scene;
  double until;
  const ViewLayout& layout;
  const RenderOptions& opts;
  const OverlayPainter& p;
  const MjText& text;
  const maps::GridSpec& g = scene.grid;
  const ViewMapping& v = layout.view;
  const Marks m = marks_for(opts);
  const double ppm = v.pixels_per_metre;
  const PixelPoint nw = v.world_to_pixel(g.origin_x, g.origin_y);
  const PixelPoint se = v.world_to_pixel(g.origin_x + g.width(), g.origin_y - g.height());
  const double lw = std::max(1.0, std::round(m.w / 3.0));  // grid line width
  const double cell_px = g.square * ppm;
  const int th = text.height();  // text height

  // Robot i's colour; a target's colour for no robot (-1 or out of range).
  Rgb8 robot_colour(int i) const {
    const bool known = i >= 0 && static_cast<std::size_t>(i) < scene.robots.size();
    return known ? scene.robots[static_cast<std::size_t>(i)].color.value_or(palette_color(i))
                 : opts.target;
  }
};

// Blocked cells hatched over the floor, then the grid: cell borders, the outline twice as thick.
void draw_cells(const Frame& f) {
  const OverlayPainter& p = f.p;
  p.color(f.opts.hatch);
  for (const BlockedCell& b : f.scene.blocked) {
    const double u0 = f.nw.u + b.col * f.cell_px, v0 = f.nw.v + b.row * f.cell_px;
    hatch_rect(p, u0, v0, u0 + f.cell_px, v0 + f.cell_px, hatch_spacing_px(f.cell_px),
               hatch_width_px(f.cell_px));
  }
  p.color(f.opts.grid_line);
  for (int c = 0; c <= f.g.cols; ++c) {
    const double u = f.nw.u + c * f.g.square * f.ppm;
    const double half = (c == 0 || c == f.g.cols) ? f.lw : f.lw / 2.0;
    p.fill_rect(u - half, f.nw.v - f.lw, u + half, f.se.v + f.lw);
  }
  for (int r = 0; r <= f.g.rows; ++r) {
    const double vv = f.nw.v + r * f.g.square * f.ppm;
    const double half = (r == 0 || r == f.g.rows) ? f.lw : f.lw / 2.0;
    p.fill_rect(f.nw.u - f.lw, vv - half, f.se.u + f.lw, vv + half);
  }
}

// Target rings, each as it stood at `until`; fills each target's look and centre.
void draw_target_rings(const Frame& f, double ring_in, double ring_out, OverlayPlaces* places) {
  places->targets.resize(f.scene.targets.size());
  for (std::size_t i = 0; i < f.scene.targets.size(); ++i) {
    const TargetMark& t = f.scene.targets[i];
    TargetPlace& tp = places->targets[i];
    tp.look = target_look(t, f.until);
    tp.centre = f.v.world_to_pixel(f.g.cell_center_x(t.col), f.g.cell_center_y(t.row));
    draw_target_ring(f.p, tp.centre, ring_in, ring_out, tp.look, f.robot_colour(t.served_by),
                     f.opts);
  }
}

// Paths, then their markers (start, end arrow or failure crosses) on top of every path.
void draw_paths(const Frame& f) {
  const OverlayPainter& p = f.p;
  std::vector<std::vector<PoseSample>> shown(f.scene.robots.size());
  for (std::size_t i = 0; i < f.scene.robots.size(); ++i) {
    const RobotTrack& r = f.scene.robots[i];
    shown[i] = track_until(r, f.until);
    p.color(r.color.value_or(palette_color(static_cast<int>(i))));
    p.polyline(pixel_path(shown[i], f.v), f.m.w);
  }
  for (std::size_t i = 0; i < f.scene.robots.size(); ++i) {
    if (shown[i].empty()) continue;
    const RobotTrack& r = f.scene.robots[i];
    const Rgb8 col = r.color.value_or(palette_color(static_cast<int>(i)));
    const PoseSample& a = shown[i].front();
    const PoseSample& b = shown[i].back();
    start_marker(p, f.v.world_to_pixel(a.x, a.y), col, f.m);
    // A robot switched off at `until` ends in its cross, not an arrow.
    if (!failed_at(r, f.until)) end_marker(p, f.v.world_to_pixel(b.x, b.y), b.yaw, col, f.m);
    for (const Failure& fail : r.failures) {
      if (fail.at_s > f.until) break;
      const std::vector<PoseSample> upto = track_until(r, fail.at_s);
      if (upto.empty()) continue;
      draw_cross(p, f.v.world_to_pixel(upto.back().x, upto.back().y), 3.0 * f.m.w, f.m.w,
                 f.m.outline, col, kOutline);
    }
  }
}

// The target labels' text and where it goes (drawn last: text_last).
struct Labels {
  std::vector<PixelPoint> at;
  std::vector<std::string> text;
};

// Target label boxes (upper right of each ring, or the next corner where that runs past the
// map's panel or into a label placed before); a served one starts with a square of the
// server's colour. Fills each target's label and swatch rectangles.
Labels draw_label_boxes(const Frame& f, double ring_out, OverlayPlaces* places) {
  const OverlayPainter& p = f.p;
  const int th = f.th;
  const double pad = std::max(1.0, th / 8.0);
  const double right_edge = f.layout.legend.width > 0 ? f.layout.legend.x : f.opts.size.width;
  const double sq = std::round(0.6 * th);  // the served square's side
  Labels labels{std::vector<PixelPoint>(f.scene.targets.size()),
                std::vector<std::string>(f.scene.targets.size())};
  std::vector<Box> placed;
  for (std::size_t i = 0; i < f.scene.targets.size(); ++i) {
    TargetPlace& tp = places->targets[i];
    if (tp.look == TargetLook::kHidden) continue;
    labels.text[i] = target_text(f.scene.targets[i], target_label(f.scene, i), tp.look);
    const PixelPoint c = tp.centre;
    const double sw = tp.look == TargetLook::kServed ? sq + th / 4.0 : 0.0;
    const double width = sw + f.text.width(labels.text[i]);
    const PixelPoint at =
        place_label(c, 0.72 * ring_out, width, th, pad, right_edge, f.opts.size.height, placed);
    const double u0 = at.u, v0 = at.v, u1 = u0 + width;
    placed.push_back({u0 - pad, v0 - pad, u1 + pad, v0 + th + pad});
    labels.at[i] = {u0 + sw, v0};
    tp.label = {static_cast<int>(std::lround(u0 - pad)), static_cast<int>(std::lround(v0 - pad)),
                static_cast<int>(std::lround(u1 - u0 + 2 * pad)),
                static_cast<int>(std::lround(th + 2 * pad))};
    p.color(f.opts.panel);
    p.fill_rect(u0 - pad, v0 - pad, u1 + pad, v0 + th + pad);
    if (sw > 0) {
      const int side = static_cast<int>(sq);
      tp.swatch = {static_cast<int>(std::lround(u0)),
                   static_cast<int>(std::lround(v0 + (th - sq) / 2.0)), side, side};
      const PixelRect& q = tp.swatch;
      p.color(kOutline);
      p.fill_rect(q.x - 1, q.y - 1, q.x + side + 1, q.y + side + 1);
      p.color(f.robot_colour(f.scene.targets[i].served_by));
      p.fill_rect(q.x, q.y, q.x + side, q.y + side);
    }
  }
  return labels;
}

// The legend's rows: the swatch and text columns, which robots are listed, where the keys go.
struct LegendRows {
  double row_h = 0;  // row pitch
  double lx = 0;     // swatch column
  double tx = 0;     // text column
  double ly0 = 0;    // title row top
  std::size_t n_robots = 0;
  std::vector<Key> keys;
  bool overflow = false;    // a row "and N more"
  std::size_t listed = 0;   // robots with a row
  std::size_t key_row = 0;  // first key's row
  double top(std::size_t k) const { return ly0 + (k + 1) * row_h; }  // row k's top
};

// Rows that fit under the legend title; a team too large for them shows its first robots and
// a row "and N more" (the paths are all drawn; only their legend entries are left out).
LegendRows legend_rows(const Frame& f) {
  const PixelRect& L = f.layout.legend;
  const int th = f.th;
  LegendRows r;
  r.row_h = 1.5 * th;
  r.lx = L.x + th;
  r.tx = r.lx + th + th / 2.0;
  r.ly0 = L.y + th;
  const std::size_t slots = L.height > 0
                                ? static_cast<std::size_t>(std::max(
                                      0.0, std::floor((L.y + L.height - 1.5 * th - r.ly0) /
                                                      r.row_h)))
                                : 0;
  r.n_robots = f.scene.robots.size();
  r.keys = legend_keys(f.scene);
  const std::size_t n_keys = r.keys.size();
  r.overflow = r.n_robots + n_keys + 1 > slots && slots >= n_keys + 2;
  r.listed = r.overflow ? slots - n_keys - 2 : r.n_robots;
  r.key_row = r.listed + (r.overflow ? 1 : 0) + 1;
  return r;
}

// One key symbol of the legend, in the row whose top is `kv`.
void draw_key(const Frame& f, Key key, double lx, double kv) {
  const OverlayPainter& p = f.p;
  const int th = f.th;
  RenderOptions key_opts = f.opts;  // the target symbols in the key colour
  key_opts.target = kKey;
  const double k_out = th / 2.0, k_in = k_out - std::max(1.5, th / 8.0);
  const PixelPoint kc{lx + th / 2.0, kv + th / 2.0};
  p.color(kKey);
  switch (key) {
    case Key::kStart:
      p.fill_disc(kc, th / 3.0);
      break;
    case Key::kEnd: {
      const auto head = arrow(kc, 0.0, 0.8 * th, 1.0);
      p.fill_convex(head);
      break;
    }
    case Key::kTarget:
      draw_target_ring(p, kc, k_in, k_out, TargetLook::kPlain, kKey, key_opts);
      break;
    case Key::kServed:
      draw_target_ring(p, kc, k_in, k_out, TargetLook::kServed, kKey, key_opts);
      break;
    case Key::kOpen:
      draw_target_ring(p, kc, k_in, k_out, TargetLook::kOpen, kKey, key_opts);
      break;
    case Key::kCancelled:
      draw_target_ring(p, kc, k_in, k_out, TargetLook::kCancelled, kKey, key_opts);
      break;
    case Key::kFailed:
      draw_cross(p, kc, th / 3.0, std::max(1.5, th / 6.0), 0.0, kKey, kKey);
      break;
    case Key::kBlocked:  // a hatched square, with the cells' own line spacing where it fits
      p.color(kOutline);
      p.fill_rect(lx - 1, kv - 1, lx + th + 1, kv + th + 1);
      p.color(f.opts.panel);
      p.fill_rect(lx, kv, lx + th, kv + th);
      p.color(f.opts.hatch);
      hatch_rect(p, lx, kv, lx + th, kv + th, std::min(hatch_spacing_px(f.cell_px), th / 3.0),
                 hatch_width_px(f.cell_px));
      break;
  }
}

// Legend panel, robot swatches and key symbols; returns the swatches (a rectangle per robot,
// empty for those without a row).
std::vector<PixelRect> draw_legend_shapes(const Frame& f, const LegendRows& rows) {
  const OverlayPainter& p = f.p;
  const PixelRect& L = f.layout.legend;
  const int th = f.th;
  std::vector<PixelRect> swatches(f.scene.robots.size());
  if (L.width <= 0) return swatches;
  p.color(f.opts.panel);
  p.fill_rect(L.x, L.y, L.x + L.width, L.y + L.height);
  p.color(f.opts.grid_line);
  p.fill_rect(L.x, L.y, L.x + f.lw, L.y + L.height);
  for (std::size_t i = 0; i < rows.listed; ++i) {
    const PixelRect sw{static_cast<int>(std::lround(rows.lx)),
                       static_cast<int>(std::lround(rows.top(i))), th, th};
    swatches[i] = sw;
    p.color(kOutline);
    p.fill_rect(sw.x - 1, sw.y - 1, sw.x + sw.width + 1, sw.y + sw.height + 1);
    p.color(f.scene.robots[i].color.value_or(palette_color(static_cast<int>(i))));
    p.fill_rect(sw.x, sw.y, sw.x + sw.width, sw.y + sw.height);
  }
  for (std::size_t k = 0; k < rows.keys.size(); ++k) {
    draw_key(f, rows.keys[k], rows.lx, rows.top(rows.key_row + k));
  }
  return swatches;
}

// Row and column numbers: every step-th when the labels would overlap (a 40-column map at
// 640 px), a step that leaves each label its own cell span, plus a little air.
void draw_grid_numbers(const Frame& f) {
  const int th = f.th;
  const double widest = f.text.width(std::to_string(std::max(f.g.rows, f.g.cols) - 1));
  const int col_step = std::max(1, static_cast<int>(std::ceil((widest + th / 2.0) / f.cell_px)));
  const int row_step = std::max(1, static_cast<int>(std::ceil(1.2 * th / f.cell_px)));
  for (int c = 0; c < f.g.cols; c += col_step) {
    const std::string s = std::to_string(c);
    const double u = f.nw.u + (c + 0.5) * f.g.square * f.ppm - f.text.width(s) / 2.0;
    f.text.draw(s, u, f.nw.v - f.lw - 1.3 * th, f.opts.text);
  }
  for (int r = 0; r < f.g.rows; r += row_step) {
    const std::string s = std::to_string(r);
    const double vv = f.nw.v + (r + 0.5) * f.g.square * f.ppm - th / 2.0;
    f.text.draw(s, f.nw.u - f.lw - th / 3.0 - f.text.width(s), vv, f.opts.text);
  }
}

// The title row: the clock at the right, the title fitted into the rest.
void draw_title(const Frame& f) {
  const int th = f.th;
  const PixelRect& T = f.layout.title;
  const double tv = T.y + (T.height - th) / 2.0;
  int clock_w = 0;
  if (f.scene.show_clock && T.height > 0 && std::isfinite(f.until)) {
    char clock[48];
    std::snprintf(clock, sizeof clock, "t = %.1f s", f.until);
    clock_w = f.text.width(clock) + th;
    f.text.draw(clock, T.x + T.width - th - f.text.width(clock), tv, f.opts.text);
  }
  if (!f.scene.title.empty() && T.height > 0) {
    f.text.draw(f.text.fit(f.scene.title, T.width - 2 * th - clock_w), th, tv, f.opts.text);
  }
}

// The legend's text: its title, the listed robots' names, "and N more", the keys' names.
void draw_legend_text(const Frame& f, const LegendRows& rows) {
  const PixelRect& L = f.layout.legend;
  if (L.width <= 0) return;
  const int tw = static_cast<int>(L.x + L.width - rows.tx) - f.th / 2;
  f.text.draw(kLegendTitle, rows.lx, rows.ly0, f.opts.text);
  for (std::size_t i = 0; i < rows.listed; ++i) {
    f.text.draw(f.text.fit(f.scene.robots[i].name, tw), rows.tx, rows.top(i), f.opts.text);
  }
  if (rows.overflow) {
    f.text.draw(f.text.fit("and " + std::to_string(rows.n_robots - rows.listed) + " more", tw),
                rows.lx, rows.top(rows.listed), f.opts.text);
  }
  for (std::size_t k = 0; k < rows.keys.size(); ++k) {
    f.text.draw(key_text(rows.keys[k]), rows.tx, rows.top(rows.key_row + k), f.opts.text);
  }
}

}  // namespace

OverlayPlaces draw_overlays(const PathScene& scene, double until, const ViewLayout& layout,
                            const RenderOptions& opts, const OverlayPainter& p,
                            const MjText& text) {
  const Frame f{scene, until, layout, opts, p, text};
  p.begin();
  draw_cells(f);
  const double ring_out = std::max(3.0 * f.m.w, 0.32 * f.g.square * f.ppm);
  const double ring_in = ring_out - std::max(2.0, 0.6 * f.m.w);
  OverlayPlaces places;
  draw_target_rings(f, ring_in, ring_out, &places);
  draw_paths(f);
  const Labels labels = draw_label_boxes(f, ring_out, &places);
  const LegendRows rows = legend_rows(f);
  places.legend_swatches = draw_legend_shapes(f, rows);
  // Text last: MuJoCo's text call changes the GL state the shapes above rely on.
  for (std::size_t i = 0; i < scene.targets.size(); ++i) {
    if (places.targets[i].look == TargetLook::kHidden) continue;
    text.draw(labels.text[i], labels.at[i].u, labels.at[i].v, opts.text);
  }
  if (opts.grid_numbers) draw_grid_numbers(f);
  draw_title(f);
  draw_legend_text(f, rows);
  return places;
}

}  // namespace garcia::render

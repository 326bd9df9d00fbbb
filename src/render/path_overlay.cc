#include "render/path_overlay.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "render/hatching.h"
#include "render/label_placer.h"
#include "render/legend.h"
#include "render/robot_colours.h"
#include "render/target_marks.h"

namespace garcia::render {
namespace {

constexpr Rgb8 kOutline{30, 30, 30};  // dark rim around markers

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
  return plan_legend(scene, text, opts, title_height_px(scene, text), grid_margin_px(text, opts))
      .width;
}

int title_height_px(const PathScene& scene, const MjText& text) {
  return scene.title.empty() && !scene.show_clock ? 0 : 2 * text.height();
}

double grid_margin_px(const MjText& text, const RenderOptions& opts) {
  const double numbers = opts.grid_numbers ? 1.6 * text.height() : 0.0;
  return std::max(numbers, 3.0 * path_width_px(opts));
}

ViewLayout overlay_layout(const PathScene& scene, const MjText& text, const RenderOptions& opts) {
  const int title_h = title_height_px(scene, text);
  const double margin = grid_margin_px(text, opts);
  const LegendPlan plan = plan_legend(scene, text, opts, title_h, margin);
  return compute_layout(opts.size, scene.grid, plan.width, title_h, margin, plan.height);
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
  const int th = text.height();                            // text height
  const std::vector<Rgb8> colours = robot_colours(scene);  // robot_colours.h

  // Robot i's colour; a target's colour for no robot (-1 or out of range).
  Rgb8 robot_colour(int i) const {
    const bool known = i >= 0 && static_cast<std::size_t>(i) < scene.robots.size();
    return known ? colours[static_cast<std::size_t>(i)] : opts.target;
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
    p.color(f.colours[i]);
    p.polyline(pixel_path(shown[i], f.v), f.m.w);
  }
  for (std::size_t i = 0; i < f.scene.robots.size(); ++i) {
    if (shown[i].empty()) continue;
    const RobotTrack& r = f.scene.robots[i];
    const Rgb8 col = f.colours[i];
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

// Label geometry: text height, padding, ring radius, the map's panel (the picture less the
// title strip and the legend), what labels keep off (the row and column numbers) and what
// they avoid where they can (the robots' start discs).
LabelGeometry label_geometry(const Frame& f, double ring_out) {
  const PixelRect& L = f.layout.legend;
  const bool bottom = L.width > 0 && L.height > 0 && L.x == 0 && L.y > 0;
  const double right = L.width > 0 && !bottom ? L.x : f.opts.size.width;
  const double lower = bottom ? L.y : f.opts.size.height;
  LabelGeometry geo{static_cast<double>(f.th),
                    std::max(1.0, f.th / 8.0),
                    ring_out,
                    Box{0.0, static_cast<double>(f.layout.title.height), right, lower},
                    {},
                    {}};
  if (f.opts.grid_numbers) {  // the bands the row and column numbers take
    const double m = f.layout.margin_px, top = f.nw.v - f.lw, left = f.nw.u - f.lw;
    geo.keep_out.push_back({left - m, top - m, f.se.u + f.lw, top});
    geo.keep_out.push_back({left - m, top - m, left, f.se.v + f.lw});
  }
  const double r = 1.8 * f.m.w;  // start discs (their rims may show)
  for (const RobotTrack& t : f.scene.robots) {
    if (t.samples.empty()) continue;
    const PixelPoint c = f.v.world_to_pixel(t.samples.front().x, t.samples.front().y);
    geo.avoid.push_back({c.u - r, c.v - r, c.u + r, c.v + r});
  }
  return geo;
}

// Each shown target's label text as of `until`: its name and verdict ("t3 12.3 s", "t3 open"),
// or (`full` false) its number alone.
std::vector<std::string> label_texts(const Frame& f, double until, bool full) {
  std::vector<std::string> out(f.scene.targets.size());
  for (std::size_t i = 0; i < f.scene.targets.size(); ++i) {
    const TargetMark& t = f.scene.targets[i];
    const TargetLook look = target_look(t, until);
    if (look == TargetLook::kHidden) continue;
    out[i] = full ? target_text(t, target_label(f.scene, i), look) : std::to_string(i);
  }
  return out;
}

// Where the labels of `texts` go (empty texts: none); a served target's full label starts
// with a square of its server's colour, sq + th / 4 wide.
std::vector<std::optional<PixelPoint>> layout_labels(const Frame& f, const LabelGeometry& geo,
                                                     const std::vector<std::string>& texts,
                                                     double until, bool full) {
  const double sq = std::round(0.6 * f.th);
  std::vector<LabelRequest> req;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    if (texts[i].empty()) continue;
    const TargetMark& t = f.scene.targets[i];
    const bool served = full && target_look(t, until) == TargetLook::kServed;
    req.push_back({f.v.world_to_pixel(f.g.cell_center_x(t.col), f.g.cell_center_y(t.row)),
                   (served ? sq + f.th / 4.0 : 0.0) + f.text.width(texts[i])});
    index.push_back(i);
  }
  const std::vector<std::optional<PixelPoint>> at = place_labels(req, geo);
  std::vector<std::optional<PixelPoint>> out(texts.size());
  for (std::size_t k = 0; k < at.size(); ++k) out[index[k]] = at[k];
  return out;
}

// Full labels ("t3 12.3 s") when those of the final picture all find a free place, else the
// targets' numbers alone (the rings show served, open and cancelled): the same choice for every
// frame of a sequence. A label without a free place is left out rather than drawn over another.
bool full_labels(const Frame& f, const LabelGeometry& geo) {
  const double end = std::numeric_limits<double>::infinity();
  const std::vector<std::string> texts = label_texts(f, end, true);
  const auto at = layout_labels(f, geo, texts, end, true);
  for (std::size_t i = 0; i < texts.size(); ++i) {
    if (!texts[i].empty() && !at[i]) return false;
  }
  return true;
}

// Target label boxes; a served one's full label starts with a square of the server's colour.
// Fills each target's label and swatch rectangles.
Labels draw_label_boxes(const Frame& f, double ring_out, OverlayPlaces* places) {
  const OverlayPainter& p = f.p;
  const int th = f.th;
  const LabelGeometry geo = label_geometry(f, ring_out);
  const double pad = geo.pad;
  const double sq = std::round(0.6 * th);  // the served square's side
  const bool full = full_labels(f, geo);
  places->full_labels = full;
  Labels labels{std::vector<PixelPoint>(f.scene.targets.size()), label_texts(f, f.until, full)};
  const auto at = layout_labels(f, geo, labels.text, f.until, full);
  for (std::size_t i = 0; i < f.scene.targets.size(); ++i) {
    TargetPlace& tp = places->targets[i];
    if (!at[i]) {
      labels.text[i].clear();  // hidden, or no free place
      continue;
    }
    const double sw = full && tp.look == TargetLook::kServed ? sq + th / 4.0 : 0.0;
    const double width = sw + f.text.width(labels.text[i]);
    const double u0 = at[i]->u, v0 = at[i]->v, u1 = u0 + width;
    labels.at[i] = {u0 + sw, v0};
    const Box b = label_box(*at[i], width, geo);  // whole pixels, as the placer kept it free
    tp.label = {static_cast<int>(b.u0), static_cast<int>(b.v0), static_cast<int>(b.u1 - b.u0),
                static_cast<int>(b.v1 - b.v0)};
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
  const LegendPlan plan =
      plan_legend(scene, text, opts, title_height_px(scene, text), grid_margin_px(text, opts));
  const LegendCanvas legend{scene, f.colours, opts, p, text, layout.legend, f.cell_px, f.lw};
  places.legend_swatches = draw_legend_shapes(legend, plan);
  places.robot_colours = f.colours;
  // Text last: MuJoCo's text call changes the GL state the shapes above rely on.
  for (std::size_t i = 0; i < scene.targets.size(); ++i) {
    if (labels.text[i].empty()) continue;
    text.draw(labels.text[i], labels.at[i].u, labels.at[i].v, opts.text);
  }
  if (opts.grid_numbers) draw_grid_numbers(f);
  draw_title(f);
  draw_legend_text(legend, plan);
  return places;
}

}  // namespace garcia::render

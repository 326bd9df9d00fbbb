#include "render/legend.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "render/hatching.h"
#include "render/target_marks.h"

namespace garcia::render {
namespace {

constexpr Rgb8 kOutline{30, 30, 30};                 // dark rim around swatches
constexpr Rgb8 kKey{120, 120, 120};                  // legend key symbols (start, end, target)
const char* const kLegendTitle = "Robots";           // the list's title
const char* const kTableTitle = "Robots by number";  // the table's title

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

int widest_key(const PathScene& s, const MjText& text) {
  int w = 0;
  for (Key k : legend_keys(s)) w = std::max(w, text.width(key_text(k)));
  return w;
}

// The list's rows (one per robot, 1.5 text heights apart): the swatch and text columns, which
// robots are listed, where the keys go. A team too large shows its first robots and a row
// "and N more" (when no table fits better).
struct ListRows {
  double row_h = 0, lx = 0, tx = 0, ly0 = 0;  // pitch, swatch and text column, title top
  std::vector<Key> keys;
  bool overflow = false;                                             // a row "and N more"
  std::size_t listed = 0;                                            // robots with a row
  std::size_t key_row = 0;                                           // first key's row
  double top(std::size_t k) const { return ly0 + (k + 1) * row_h; }  // row k's top
};

ListRows list_rows(const PathScene& s, int th, PixelRect L) {
  ListRows r;
  r.row_h = 1.5 * th;
  r.lx = L.x + th;
  r.tx = r.lx + th + th / 2.0;
  r.ly0 = L.y + th;
  const std::size_t slots =
      L.height > 0 ? static_cast<std::size_t>(
                         std::max(0.0, std::floor((L.y + L.height - 1.5 * th - r.ly0) / r.row_h)))
                   : 0;
  const std::size_t n = s.robots.size();
  r.keys = legend_keys(s);
  const std::size_t n_keys = r.keys.size();
  r.overflow = n + n_keys + 1 > slots && slots >= n_keys + 2;
  r.listed = r.overflow ? slots - n_keys - 2 : n;
  r.key_row = r.listed + (r.overflow ? 1 : 0) + 1;
  return r;
}

// The table's pieces: swatch side, key column width, where the title, cells and keys go.
struct TableGeom {
  int th = 0;
  double sw = 0, x0 = 0, title_v = 0, top = 0, key_u = 0, key_top = 0;
  PixelRect cell(const LegendPlan& p, std::size_t k) const {  // entry k, column by column
    const std::size_t r = k % static_cast<std::size_t>(p.rows);
    const std::size_t c = k / static_cast<std::size_t>(p.rows);
    return {static_cast<int>(std::lround(x0 + c * p.cell_w)),
            static_cast<int>(std::lround(top + r * p.row_h)), static_cast<int>(p.cell_w),
            static_cast<int>(p.row_h)};
  }
};

TableGeom table_geom(const LegendPlan& p, int th, PixelRect L) {
  TableGeom g;
  g.th = th;
  g.sw = std::round(0.8 * th);
  g.x0 = L.x + th;
  g.title_v = p.bottom ? L.y + th / 2.0 : L.y + th;
  g.top = g.title_v + p.row_h;
  g.key_u = p.bottom ? g.x0 + p.cols * p.cell_w + th / 2.0 : g.x0;
  g.key_top = p.bottom ? g.top : g.top + p.rows * p.row_h + th / 2.0;
  return g;
}

// A table of `cols` x `rows` for n robots, listing what fits (the last cell says "+N").
void fill_table(LegendPlan* p, std::size_t n) {
  const std::size_t cap = static_cast<std::size_t>(p->cols) * static_cast<std::size_t>(p->rows);
  p->listed = n <= cap ? n : cap - 1;
}

}  // namespace

LegendPlan plan_legend(const PathScene& scene, const MjText& text, const RenderOptions& opts,
                       int title_h, double margin_px) {
  LegendPlan list;
  if (!opts.legend) return list;
  const int th = text.height();
  const ImageSize size = opts.size;
  const int tit = std::clamp(title_h, 0, size.height / 4);
  int widest = text.width(kLegendTitle);
  for (const RobotTrack& r : scene.robots) widest = std::max(widest, text.width(r.name));
  widest = std::max(widest, widest_key(scene, text));
  list.width = th + th + th / 2 + widest + th;  // pad, swatch, gap, text, pad
  const std::size_t n = scene.robots.size();
  const ListRows rows = list_rows(scene, th, {0, tit, list.width, size.height - tit});
  list.listed = rows.listed;
  if (!rows.overflow) return list;  // every robot has a row (or the panel holds no list at all)
  // A table: entries of swatch and number, keys beside (bottom) or under it (right).
  LegendPlan t;
  t.table = true;
  t.row_h = std::round(1.2 * th);
  const double sw = std::round(0.8 * th);
  t.cell_w = sw + std::round(th / 4.0) + text.width(std::to_string(n > 0 ? n - 1 : 0)) +
             std::round(0.6 * th);
  const double key_w = th + th / 2.0 + widest_key(scene, text);
  const double title_w = text.width(kTableTitle);
  const std::size_t n_keys = legend_keys(scene).size();
  auto ceil_div = [](std::size_t a, std::size_t b) { return b == 0 ? 0 : (a + b - 1) / b; };
  LegendPlan right = t;  // rows down the panel, as many columns as needed, up to half the width
  const double body = size.height - tit - 2.0 * th - right.row_h - n_keys * right.row_h;
  right.rows = std::max(1, static_cast<int>(std::floor(body / right.row_h)));
  right.cols = std::max<int>(1, static_cast<int>(ceil_div(n, right.rows)));
  const int max_cols = std::max(1, static_cast<int>((size.width / 2 - 1.5 * th) / t.cell_w));
  right.cols = std::min(right.cols, max_cols);
  right.rows =
      std::min<int>(right.rows, std::max<int>(1, static_cast<int>(ceil_div(n, right.cols))));
  right.width = static_cast<int>(
      std::ceil(th + std::max({right.cols * t.cell_w, key_w, title_w}) + th / 2.0));
  fill_table(&right, n);
  LegendPlan bottom = t;  // columns across the picture, keys at the end, as many rows as needed
  bottom.bottom = true;
  bottom.cols = std::max(1, static_cast<int>((size.width - 2.0 * th - key_w) / t.cell_w));
  bottom.rows = std::max<int>(1, static_cast<int>(ceil_div(n, bottom.cols)));
  const int max_rows =
      std::max(1, static_cast<int>(((size.height - tit) / 2 - th - t.row_h) / t.row_h));
  bottom.rows = std::min(bottom.rows, max_rows);
  bottom.height =
      static_cast<int>(std::ceil(th + t.row_h + std::max<double>(bottom.rows, n_keys) * t.row_h));
  fill_table(&bottom, n);
  if (bottom.height > (size.height - tit) / 2) bottom.listed = 0;  // the keys do not fit
  // The one that lists more robots, then the one that leaves the map larger.
  auto ppm = [&](const LegendPlan& p) {
    return compute_layout(size, scene.grid, p.width, tit, margin_px, p.height)
        .view.pixels_per_metre;
  };
  LegendPlan best = right;
  if (bottom.listed > right.listed || (bottom.listed == right.listed && ppm(bottom) > ppm(right))) {
    best = bottom;
  }
  return best.listed > list.listed ? best : list;
}

namespace {

// One key symbol of the legend, th x th with its top-left corner at (lx, kv).
void draw_key(const LegendCanvas& c, Key key, double lx, double kv) {
  const OverlayPainter& p = c.p;
  const int th = c.text.height();
  RenderOptions key_opts = c.opts;  // the target symbols in the key colour
  key_opts.target = kKey;
  const double k_out = th / 2.0, k_in = k_out - std::max(1.5, th / 8.0);
  const PixelPoint kc{lx + th / 2.0, kv + th / 2.0};
  p.color(kKey);
  switch (key) {
    case Key::kStart:
      p.fill_disc(kc, th / 3.0);
      break;
    case Key::kEnd: {  // an arrow head pointing East, as path_overlay.cc draws end markers
      const double len = 0.8 * th, half = 0.62 * len;
      const std::array<PixelPoint, 3> head = {PixelPoint{kc.u + 0.6 * len, kc.v},
                                              PixelPoint{kc.u - 0.4 * len, kc.v + half},
                                              PixelPoint{kc.u - 0.4 * len, kc.v - half}};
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
      p.color(c.opts.panel);
      p.fill_rect(lx, kv, lx + th, kv + th);
      p.color(c.opts.hatch);
      hatch_rect(p, lx, kv, lx + th, kv + th, std::min(hatch_spacing_px(c.cell_px), th / 3.0),
                 hatch_width_px(c.cell_px));
      break;
  }
}

// A swatch of `col` with a dark rim.
void swatch(const OverlayPainter& p, const PixelRect& sw, Rgb8 col) {
  p.color(kOutline);
  p.fill_rect(sw.x - 1, sw.y - 1, sw.x + sw.width + 1, sw.y + sw.height + 1);
  p.color(col);
  p.fill_rect(sw.x, sw.y, sw.x + sw.width, sw.y + sw.height);
}

}  // namespace

std::vector<PixelRect> draw_legend_shapes(const LegendCanvas& c, const LegendPlan& plan) {
  const OverlayPainter& p = c.p;
  const PixelRect& L = c.panel;
  const int th = c.text.height();
  std::vector<PixelRect> swatches(c.scene.robots.size());
  if (L.width <= 0 || L.height <= 0) return swatches;
  p.color(c.opts.panel);
  p.fill_rect(L.x, L.y, L.x + L.width, L.y + L.height);
  p.color(c.opts.grid_line);
  if (plan.bottom) {
    p.fill_rect(L.x, L.y, L.x + L.width, L.y + c.line_w);
  } else {
    p.fill_rect(L.x, L.y, L.x + c.line_w, L.y + L.height);
  }
  const std::vector<Key> keys = legend_keys(c.scene);
  if (!plan.table) {
    const ListRows rows = list_rows(c.scene, th, L);
    for (std::size_t i = 0; i < rows.listed; ++i) {
      swatches[i] = {static_cast<int>(std::lround(rows.lx)),
                     static_cast<int>(std::lround(rows.top(i))), th, th};
      swatch(p, swatches[i], c.colours[i]);
    }
    for (std::size_t k = 0; k < keys.size(); ++k) {
      draw_key(c, keys[k], rows.lx, rows.top(rows.key_row + k));
    }
    return swatches;
  }
  const TableGeom g = table_geom(plan, th, L);
  const int side = static_cast<int>(g.sw);
  for (std::size_t i = 0; i < plan.listed; ++i) {
    const PixelRect cell = g.cell(plan, i);
    swatches[i] = {cell.x, static_cast<int>(std::lround(cell.y + (plan.row_h - g.sw) / 2.0)), side,
                   side};
    swatch(p, swatches[i], c.colours[i]);
  }
  for (std::size_t k = 0; k < keys.size(); ++k) {
    draw_key(c, keys[k], g.key_u, g.key_top + k * plan.row_h + (plan.row_h - th) / 2.0);
  }
  return swatches;
}

void draw_legend_text(const LegendCanvas& c, const LegendPlan& plan) {
  const PixelRect& L = c.panel;
  if (L.width <= 0 || L.height <= 0) return;
  const int th = c.text.height();
  const std::vector<Key> keys = legend_keys(c.scene);
  const Rgb8 ink = c.opts.text;
  if (!plan.table) {
    const ListRows rows = list_rows(c.scene, th, L);
    const int tw = static_cast<int>(L.x + L.width - rows.tx) - th / 2;
    c.text.draw(kLegendTitle, rows.lx, rows.ly0, ink);
    for (std::size_t i = 0; i < rows.listed; ++i) {
      c.text.draw(c.text.fit(c.scene.robots[i].name, tw), rows.tx, rows.top(i), ink);
    }
    if (rows.overflow) {
      const std::size_t more = c.scene.robots.size() - rows.listed;
      c.text.draw(c.text.fit("and " + std::to_string(more) + " more", tw), rows.lx,
                  rows.top(rows.listed), ink);
    }
    for (std::size_t k = 0; k < keys.size(); ++k) {
      c.text.draw(key_text(keys[k]), rows.tx, rows.top(rows.key_row + k), ink);
    }
    return;
  }
  const TableGeom g = table_geom(plan, th, L);
  const std::size_t n = c.scene.robots.size();
  c.text.draw(kTableTitle, g.x0, g.title_v, ink);
  const double dv = (plan.row_h - th) / 2.0;
  for (std::size_t i = 0; i < plan.listed; ++i) {
    const PixelRect cell = g.cell(plan, i);
    c.text.draw(std::to_string(i), cell.x + g.sw + std::round(th / 4.0), cell.y + dv, ink);
  }
  if (plan.listed < n) {
    const PixelRect cell = g.cell(plan, plan.listed);
    c.text.draw(c.text.fit("+" + std::to_string(n - plan.listed), cell.width), cell.x, cell.y + dv,
                ink);
  }
  for (std::size_t k = 0; k < keys.size(); ++k) {
    c.text.draw(key_text(keys[k]), g.key_u + th + th / 2.0, g.key_top + k * plan.row_h + dv, ink);
  }
}

}  // namespace garcia::render

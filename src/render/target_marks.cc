#include "render/target_marks.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace garcia::render {

TargetLook target_look(const TargetMark& t, double until) {
  if (t.appear_s > until) return TargetLook::kHidden;
  if (!t.judged) return TargetLook::kPlain;
  if (t.served_s && *t.served_s <= until) return TargetLook::kServed;
  if (t.cancelled_s && *t.cancelled_s <= until) return TargetLook::kCancelled;
  return TargetLook::kOpen;
}

std::string target_text(const TargetMark& t, const std::string& name, TargetLook look) {
  switch (look) {
    case TargetLook::kServed: {
      char buf[32];
      std::snprintf(buf, sizeof buf, " %.1f s", t.served_s.value_or(0.0));
      return name + buf;
    }
    case TargetLook::kOpen:
      return name + " open";
    case TargetLook::kCancelled:
      return name + " cancelled";
    default:
      return name;
  }
}

void draw_target_ring(const OverlayPainter& p, PixelPoint c, double r_in, double r_out,
                      TargetLook look, Rgb8 server, const RenderOptions& opts) {
  const double w = r_out - r_in;
  switch (look) {
    case TargetLook::kHidden:
      return;
    case TargetLook::kServed:  // a band of the server's colour inside the ring (an arrow
      p.color(server);         // ending on the cell stays visible in the middle)
      p.ring(c, 0.6 * r_in, r_in + 0.5);
      [[fallthrough]];
    case TargetLook::kPlain:
      p.color(opts.target);
      p.ring(c, r_in, r_out);
      return;
    case TargetLook::kOpen: {  // 12 dashes, each half of its 30 degrees
      constexpr int kDashes = 12;
      const double r = (r_in + r_out) / 2.0;
      p.color(opts.target);
      for (int k = 0; k < kDashes; ++k) {
        const double a0 = 2.0 * std::numbers::pi * k / kDashes;
        const double a1 = a0 + std::numbers::pi / kDashes;
        const PixelPoint from{c.u + r * std::cos(a0), c.v - r * std::sin(a0)};
        const PixelPoint to{c.u + r * std::cos(a1), c.v - r * std::sin(a1)};
        p.segment(from, to, w);
      }
      return;
    }
    case TargetLook::kCancelled: {  // struck from lower left to upper right
      p.color(opts.cancelled);
      p.ring(c, r_in, r_out);
      const double d = r_out / std::numbers::sqrt2;
      p.segment({c.u - d, c.v + d}, {c.u + d, c.v - d}, w);
      return;
    }
  }
}

void draw_cross(const OverlayPainter& p, PixelPoint c, double half, double width, double rim,
                Rgb8 col, Rgb8 outline) {
  const std::array<std::array<PixelPoint, 2>, 2> strokes = {
      {{{{c.u - half, c.v - half}, {c.u + half, c.v + half}}},
       {{{c.u - half, c.v + half}, {c.u + half, c.v - half}}}}};
  p.color(outline);
  const double h = half + rim / std::numbers::sqrt2;  // the rim around the stroke ends too
  p.segment({c.u - h, c.v - h}, {c.u + h, c.v + h}, width + 2.0 * rim);
  p.segment({c.u - h, c.v + h}, {c.u + h, c.v - h}, width + 2.0 * rim);
  p.color(col);
  for (const auto& s : strokes) p.segment(s[0], s[1], width);
}

bool failed_at(const RobotTrack& r, double until) {
  for (const Failure& f : r.failures) {
    if (f.at_s <= until && (std::isinf(f.recovered_s) || until < f.recovered_s)) return true;
  }
  return false;
}

}  // namespace garcia::render

#include "render/label_placer.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace garcia::render {

Box label_box(PixelPoint at, double width, const LabelGeometry& g) {
  return {std::floor(at.u - g.pad), std::floor(at.v - g.pad), std::ceil(at.u + width + g.pad),
          std::ceil(at.v + g.text_h + g.pad)};
}

namespace {

// The candidate text corners of a label of width w beside a ring at c, in trial order.
std::array<PixelPoint, 16> candidates(PixelPoint c, double w, const LabelGeometry& g) {
  const double off = 0.72 * g.ring_r, th = g.text_h, far = off + th, farther = far + th;
  const double side = g.ring_r + g.pad + 1.0;  // clear of the ring beside it
  return {{{c.u + off, c.v - off - th},
           {c.u - off - w, c.v - off - th},
           {c.u + off, c.v + off},
           {c.u - off - w, c.v + off},
           {c.u + side, c.v - th / 2.0},
           {c.u - side - w, c.v - th / 2.0},
           {c.u - w / 2.0, c.v - side - th},
           {c.u - w / 2.0, c.v + side},
           {c.u + far, c.v - far - th},
           {c.u - far - w, c.v - far - th},
           {c.u + far, c.v + far},
           {c.u - far - w, c.v + far},
           {c.u + farther, c.v - farther - th},
           {c.u - farther - w, c.v - farther - th},
           {c.u + farther, c.v + farther},
           {c.u - farther - w, c.v + farther}}};
}

bool inside(const Box& b, const Box& region) {
  return b.u0 >= region.u0 && b.v0 >= region.v0 && b.u1 <= region.u1 && b.v1 <= region.v1;
}

}  // namespace

std::vector<std::optional<PixelPoint>> place_labels(const std::vector<LabelRequest>& labels,
                                                    const LabelGeometry& g) {
  // Each ring's square, slightly inside so that a label touching a ring's rim still fits.
  const double r = 0.9 * g.ring_r;
  std::vector<Box> rings;
  rings.reserve(labels.size());
  for (const LabelRequest& l : labels) {
    rings.push_back({l.ring.u - r, l.ring.v - r, l.ring.u + r, l.ring.v + r});
  }
  std::vector<std::optional<PixelPoint>> out(labels.size());
  std::vector<Box> placed;
  auto hits = [](const std::vector<Box>& boxes, const Box& b) {
    return std::any_of(boxes.begin(), boxes.end(), [&](const Box& o) { return o.overlaps(b); });
  };
  for (std::size_t i = 0; i < labels.size(); ++i) {
    for (const bool strict : {true, false}) {
      for (const PixelPoint& q : candidates(labels[i].ring, labels[i].width, g)) {
        const Box b = label_box(q, labels[i].width, g);
        if (!inside(b, g.region) || hits(g.keep_out, b) || hits(placed, b)) continue;
        if (strict && hits(g.avoid, b)) continue;
        bool on_ring = false;
        for (std::size_t j = 0; j < rings.size() && !on_ring; ++j) {
          on_ring = j != i && rings[j].overlaps(b);
        }
        if (on_ring) continue;
        out[i] = q;
        placed.push_back(b);
        break;
      }
      if (out[i]) break;
    }
  }
  return out;
}

}  // namespace garcia::render

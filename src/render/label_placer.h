// Where target labels go: beside their ring, inside the map's panel, never over another label
// or another target's ring. Pure geometry (pixels), so a caller can try a set of labels
// before drawing any.
#pragma once

#include <optional>
#include <vector>

#include "render/view_layout.h"

namespace garcia::render {

// A box in continuous pixels (left, top, right, bottom).
struct Box {
  double u0, v0, u1, v1;
  bool overlaps(const Box& o) const { return u0 < o.u1 && o.u0 < u1 && v0 < o.v1 && o.v0 < v1; }
};

struct LabelRequest {
  PixelPoint ring;     // centre of the ring it names
  double width = 0.0;  // text (and swatch) width, pixels, without padding
};

struct LabelGeometry {
  double text_h = 0.0;        // text height
  double pad = 0.0;           // padding around the text, part of the box
  double ring_r = 0.0;        // outer radius of every ring
  Box region{};               // where boxes may go (the map's panel)
  std::vector<Box> keep_out;  // boxes no label may overlap (the grid's number bands)
  std::vector<Box> avoid;     // boxes a label overlaps only where nothing else is free
};

// The top-left text corner of each label (nullopt: no free place, the label is left out).
// Tried in order: upper right, upper left, lower right, lower left of the ring at 0.72 ring
// radii, then right, left, above, below, then the four corners one and two text heights
// farther out; the first whose padded box lies in the region and overlaps no keep-out box, no
// label placed before (in request order), no other request's ring and no avoid box; failing
// that, the first of them that overlaps only avoid boxes.
std::vector<std::optional<PixelPoint>> place_labels(const std::vector<LabelRequest>& labels,
                                                    const LabelGeometry& g);

// The padded box of a label whose text corner is at `at`, rounded out to whole pixels.
Box label_box(PixelPoint at, double width, const LabelGeometry& g);

}  // namespace garcia::render

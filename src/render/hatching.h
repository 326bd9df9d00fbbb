// Hatching: parallel diagonal lines ("/", 45 degrees) over a pixel rectangle, clipped to it,
// on a pattern anchored to the picture so that neighbouring hatched cells join up. Used for the
// cells the occupancy map blocks and for their legend key.
#pragma once

#include "render/overlay_painter.h"

namespace garcia::render {

// Hatch spacing (pixels between lines, measured along u) and line width for a cell of
// `cell_px` pixels: about five lines a cell, never closer than 7 px.
double hatch_spacing_px(double cell_px);
double hatch_width_px(double cell_px);

// Draws the lines u + v = k * spacing that cross [u0, u1] x [v0, v1] in the current colour.
void hatch_rect(const OverlayPainter& p, double u0, double v0, double u1, double v1, double spacing,
                double width);

}  // namespace garcia::render

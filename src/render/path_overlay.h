// The flat layer drawn over the model: grid with row/column numbers, numbered target rings,
// robot paths with start discs and end arrows, title and legend. Layout sizes are measured
// with the same fonts the drawing uses.
#pragma once

#include <vector>

#include "render/mj_text.h"
#include "render/overlay_painter.h"
#include "render/path_scene.h"
#include "render/render_options.h"
#include "render/view_layout.h"

namespace garcia::render {

double path_width_px(const RenderOptions& opts);  // line width robots' paths get
int legend_width_px(const PathScene& scene, const MjText& text, const RenderOptions& opts);
int title_height_px(const PathScene& scene, const MjText& text);       // 0 without a title
double grid_margin_px(const MjText& text, const RenderOptions& opts);  // band for numbers

// The layout render() uses for this scene, size and font.
ViewLayout overlay_layout(const PathScene& scene, const MjText& text, const RenderOptions& opts);

// Draws everything on the current framebuffer; paths up to time `until`. Returns the legend
// swatch rectangle of each robot (empty rectangles without a legend).
std::vector<PixelRect> draw_overlays(const PathScene& scene, double until, const ViewLayout& layout,
                                     const RenderOptions& opts, const OverlayPainter& paint,
                                     const MjText& text);

}  // namespace garcia::render

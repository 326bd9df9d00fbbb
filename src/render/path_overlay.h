// The flat layer drawn over the model: grid with row/column numbers, numbered target rings,
// robot paths with start discs and end arrows, title and legend (legend.h). Labels never
// overlap (label_placer.h). Layout sizes are measured with the same fonts the drawing uses.
#pragma once

#include <vector>

#include "render/mj_text.h"
#include "render/overlay_painter.h"
#include "render/path_scene.h"
#include "render/render_options.h"
#include "render/target_marks.h"
#include "render/view_layout.h"

namespace garcia::render {

double path_width_px(const RenderOptions& opts);  // line width robots' paths get
// Width of the legend panel at the right (0: none, or a strip under the map: legend.h).
int legend_width_px(const PathScene& scene, const MjText& text, const RenderOptions& opts);
int title_height_px(const PathScene& scene, const MjText& text);       // 0 without a title
double grid_margin_px(const MjText& text, const RenderOptions& opts);  // band for numbers

// The layout render() uses for this scene, size and font.
ViewLayout overlay_layout(const PathScene& scene, const MjText& text, const RenderOptions& opts);

// Where draw_overlays() put the marks a caller may look for.
struct OverlayPlaces {
  std::vector<PixelRect> legend_swatches;  // robots[i]'s (empty: no legend, or past its rows)
  std::vector<TargetPlace> targets;        // targets[j]'s look, ring centre, label and swatch
  std::vector<Rgb8> robot_colours;         // robots[i]'s colour as drawn (robot_colours.h)
  bool full_labels = true;                 // labels with verdicts (false: target names only)
};

// Draws everything on the current framebuffer as at time `until`: paths up to it, targets as
// they stood then (target_marks.h), a cross where a robot failed by then.
OverlayPlaces draw_overlays(const PathScene& scene, double until, const ViewLayout& layout,
                            const RenderOptions& opts, const OverlayPainter& paint,
                            const MjText& text);

}  // namespace garcia::render

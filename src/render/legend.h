// The legend: a panel at the right listing each robot's colour and name and the symbols the
// picture uses; a team too large for that list gets a table of colour and robot number
// instead, at the right or in a strip under the map, whichever leaves the map larger.
#pragma once

#include <cstddef>
#include <vector>

#include "render/mj_text.h"
#include "render/overlay_painter.h"
#include "render/path_scene.h"
#include "render/render_options.h"
#include "render/view_layout.h"

namespace garcia::render {

// What the legend holds and the room it takes.
struct LegendPlan {
  bool table = false;      // a table of numbers (else one row per robot with its name)
  bool bottom = false;     // the table is a strip under the map (else a panel at the right)
  int width = 0;           // panel width for compute_layout (0: none, or bottom)
  int height = 0;          // strip height for compute_layout (0: at the right)
  int cols = 0;            // table columns
  int rows = 0;            // table rows
  double row_h = 0.0;      // table row pitch
  double cell_w = 0.0;     // table column pitch
  std::size_t listed = 0;  // robots with an entry (table: the rest are counted "+N")
};

// The plan for this scene, picture size and font (opts.legend false: no legend).
LegendPlan plan_legend(const PathScene& scene, const MjText& text, const RenderOptions& opts,
                       int title_h, double margin_px);

// What draw_legend needs besides the plan.
struct LegendCanvas {
  const PathScene& scene;
  const std::vector<Rgb8>& colours;  // each robot's colour
  const RenderOptions& opts;
  const OverlayPainter& p;
  const MjText& text;
  PixelRect panel;  // the layout's legend rectangle
  double cell_px;   // a grid cell in pixels (the blocked key's hatch spacing)
  double line_w;    // separator line width
};

// Shapes first (panel, swatches, key symbols): returns each robot's swatch (empty: no entry).
std::vector<PixelRect> draw_legend_shapes(const LegendCanvas& c, const LegendPlan& plan);
// Then text (MuJoCo's text call changes the GL state the shapes rely on).
void draw_legend_text(const LegendCanvas& c, const LegendPlan& plan);

}  // namespace garcia::render

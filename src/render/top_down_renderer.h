// Off-screen top-down pictures of an arena: MuJoCo draws the model (floor, walls, robots)
// seen from straight above, then flat overlays draw the grid, targets, each robot's path with
// start and end markers, and a legend, like Figure 27 of the thesis. OSMesa, no display.
//
//   TopDownRenderer r(model, {.size = {1280, 960}});
//   RenderedFrame f = r.render(scene, data);        // final picture
//   write_png("paths.png", f.image);
//   f.layout.view.world_to_pixel(x, y);             // where a world point landed
//
// The object owns an OSMesa context and must be used on the thread that created it.
#pragma once

#include <mujoco/mujoco.h>

#include <limits>
#include <memory>
#include <vector>

#include "render/image.h"
#include "render/path_scene.h"
#include "render/render_options.h"
#include "render/target_marks.h"
#include "render/view_layout.h"

namespace garcia::render {

struct RenderedFrame {
  Image image;                             // the picture, top row first
  ViewLayout layout;                       // world <-> pixel mapping and panel rectangles
  std::vector<PixelRect> legend_swatches;  // swatch of robots[i] (empty: past what the legend fits)
  std::vector<TargetPlace> targets;        // how targets[j] was drawn and where (target_marks.h)
  std::vector<Rgb8> robot_colours;         // robots[i]'s colour as drawn (robot_colours.h)
  bool full_labels = true;                 // labels with verdicts (false: target names only)
};

class TopDownRenderer {
 public:
  // Copies model (nullptr: overlays only) and opens an OSMesa context and MuJoCo's off-screen
  // buffer of opts.size. Throws std::invalid_argument for a bad size or option and
  // std::runtime_error when no OpenGL context can be made.
  explicit TopDownRenderer(const mjModel* model, const RenderOptions& opts = {});
  ~TopDownRenderer();
  TopDownRenderer(const TopDownRenderer&) = delete;
  TopDownRenderer& operator=(const TopDownRenderer&) = delete;

  // Draws the scene. data (nullable, same model) gives the bodies' poses; tracks with a
  // `body` move that body to their pose at time `until`. Paths are drawn up to `until`
  // (interpolated there), so a frame sequence is render() at increasing times. Text uses
  // MuJoCo's font for the picture height, one step smaller for more than 24 robots or targets.
  RenderedFrame render(const PathScene& scene, const mjData* data = nullptr,
                       double until = std::numeric_limits<double>::infinity());

  ViewLayout layout_for(const PathScene& scene) const;  // where render() would put things
  const RenderOptions& options() const;                 // as given (size validated)

 private:
  void use_fonts_for(const PathScene& scene) const;  // the scene's font scale in the context
  struct Impl;                                       // GL context, model copy, MuJoCo render state
  std::unique_ptr<Impl> impl_;                       // never null
};

}  // namespace garcia::render

// How a top-down picture is drawn: size, anti-aliasing, what is shown and the colours.
#pragma once

#include "render/image.h"

namespace garcia::render {

struct RenderOptions {
  ImageSize size{1280, 960};      // picture size (see render_size.h for the limits)
  int samples = 0;                // multisample anti-aliasing: 0, 2, 4 or 8 (4 smooths diagonals
                                  // and circles at ~3x the time on llvmpipe)
  bool effects = false;           // MuJoCo's shadows, reflections, skybox, fog and haze (a top-down
                                  // view needs none; turning them on costs about twice the time)
  bool draw_model = true;         // draw the MuJoCo model's geoms under the overlays
  bool legend = true;             // legend panel on the right
  bool grid_numbers = true;       // row numbers left, column numbers above the grid
  double path_width_px = 0.0;     // path line width; 0 picks one from the picture size
  double camera_height = 50.0;    // metres above the floor for the model pass
  Rgb8 page{250, 250, 246};       // colour where the model draws nothing
  Rgb8 grid_line{90, 90, 90};     // cell borders
  Rgb8 target{25, 25, 25};        // target rings
  Rgb8 cancelled{150, 150, 150};  // rings of cancelled targets
  Rgb8 text{20, 20, 20};          // labels and legend text
  Rgb8 panel{255, 255, 255};      // legend and label backgrounds
  Rgb8 hatch{45, 45, 55};         // diagonal lines over blocked cells
};

}  // namespace garcia::render

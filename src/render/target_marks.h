// A mission's marks on a top-down picture at a time `until`: how each target looks (hidden before
// it appears, plain without a verdict, open, served, cancelled), its label text, its ring, and
// the cross (X) at a failed robot's pose. path_overlay.cc places and draws them.
#pragma once

#include <string>

#include "render/overlay_painter.h"
#include "render/path_scene.h"
#include "render/render_options.h"

namespace garcia::render {

enum class TargetLook {
  kHidden,     // not appeared by `until`: nothing drawn
  kPlain,      // no verdict known (TargetMark::judged false): the plain ring
  kOpen,       // appeared, neither served nor cancelled by `until`: dashed ring, "open"
  kServed,     // served by `until`: a band of the server's colour inside the ring, "<time> s"
  kCancelled,  // cancelled by `until`: grey ring struck through, "cancelled"
};

TargetLook target_look(const TargetMark& t, double until);
// The label: `name` alone (plain), then "12.3 s" (served), "open" or "cancelled".
std::string target_text(const TargetMark& t, const std::string& name, TargetLook look);

// Where one target's marks landed (RenderedFrame::targets).
struct TargetPlace {
  TargetLook look = TargetLook::kHidden;  // as drawn
  PixelPoint centre;                      // cell centre
  PixelRect label;                        // label box (empty when hidden)
  PixelRect swatch;                       // served: square of the server's colour in the box
};

// The ring of a target at centre c: plain and served solid (served with a band of `server`
// inside it), open dashed, cancelled grey with a stroke across (opts.target / opts.cancelled).
void draw_target_ring(const OverlayPainter& p, PixelPoint c, double r_in, double r_out,
                      TargetLook look, Rgb8 server, const RenderOptions& opts);
// An X of half-size `half` and stroke `width` in `col`, rimmed by `rim` pixels of `outline`.
void draw_cross(const OverlayPainter& p, PixelPoint c, double half, double width, double rim,
                Rgb8 col, Rgb8 outline);
// Switched off at `until`: a failure began at or before it and had not recovered by then.
bool failed_at(const RobotTrack& r, double until);

}  // namespace garcia::render

#include "render/overlay_painter.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace garcia::render {
namespace {

// Circle segments for a radius in pixels: enough that the polygon is within 0.25 px of the
// circle, at least 12.
int segments_for(double r) {
  const double step = 2.0 * std::acos(std::clamp(1.0 - 0.25 / std::max(r, 0.5), -1.0, 1.0));
  return std::clamp(static_cast<int>(std::ceil(2.0 * std::numbers::pi / step)), 12, 256);
}

void vertex(double u, double v) {
  glVertex2d(u, v);
}

}  // namespace

void OverlayPainter::begin() const {
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_TEXTURE_CUBE_MAP);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_FOG);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_COLOR_MATERIAL);
  glDisable(GL_NORMALIZE);
  glDisable(GL_CLIP_PLANE0);
  glDepthMask(GL_FALSE);
  glShadeModel(GL_FLAT);
  glViewport(0, 0, size_.width, size_.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  // Row coordinate v grows downwards, as in the image.
  glOrtho(0.0, size_.width, size_.height, 0.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

void OverlayPainter::color(Rgb8 c) const {
  glColor3ub(c[0], c[1], c[2]);
}

void OverlayPainter::fill_rect(double u0, double v0, double u1, double v1) const {
  glBegin(GL_QUADS);
  vertex(u0, v0);
  vertex(u1, v0);
  vertex(u1, v1);
  vertex(u0, v1);
  glEnd();
}

void OverlayPainter::fill_disc(PixelPoint c, double r) const {
  const int n = segments_for(r);
  glBegin(GL_TRIANGLE_FAN);
  vertex(c.u, c.v);
  for (int i = 0; i <= n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    vertex(c.u + r * std::cos(a), c.v + r * std::sin(a));
  }
  glEnd();
}

void OverlayPainter::ring(PixelPoint c, double r_in, double r_out) const {
  const int n = segments_for(r_out);
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    const double ca = std::cos(a), sa = std::sin(a);
    vertex(c.u + r_out * ca, c.v + r_out * sa);
    vertex(c.u + r_in * ca, c.v + r_in * sa);
  }
  glEnd();
}

void OverlayPainter::fill_convex(std::span<const PixelPoint> pts) const {
  glBegin(GL_POLYGON);
  for (const PixelPoint& p : pts) vertex(p.u, p.v);
  glEnd();
}

void OverlayPainter::segment(PixelPoint a, PixelPoint b, double width) const {
  const double du = b.u - a.u, dv = b.v - a.v;
  const double len = std::hypot(du, dv);
  if (len <= 0.0) return;
  const double nu = -dv / len * width / 2.0, nv = du / len * width / 2.0;
  glBegin(GL_QUADS);
  vertex(a.u + nu, a.v + nv);
  vertex(b.u + nu, b.v + nv);
  vertex(b.u - nu, b.v - nv);
  vertex(a.u - nu, a.v - nv);
  glEnd();
}

void OverlayPainter::polyline(std::span<const PixelPoint> pts, double width) const {
  if (pts.empty()) return;
  for (std::size_t i = 1; i < pts.size(); ++i) segment(pts[i - 1], pts[i], width);
  // Round joins and caps: a disc at every vertex.
  for (const PixelPoint& p : pts) fill_disc(p, width / 2.0);
}

}  // namespace garcia::render

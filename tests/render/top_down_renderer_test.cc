// The top-down renderer on a real OSMesa context and MuJoCo's real renderer: picture size,
// exact path colours, clean background, markers, legend, the world -> pixel mapping of the
// model pass, determinism, and rejection of bad sizes.
#include "render/top_down_renderer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>

#include "render/path_overlay.h"
#include "render/png_io.h"
#include "render/render_size.h"
#include "render_test_scene.h"

namespace garcia::render {
namespace {

using testing::WarningTrap;

int channel_gap(Rgb8 a, Rgb8 b) {
  int d = 0;
  for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int{a[k]} - int{b[k]}));
  return d;
}

Rgb8 pixel_at(const Image& img, PixelPoint p) {
  return img.at(static_cast<int>(std::floor(p.u)), static_cast<int>(std::floor(p.v)));
}

// Distance in pixels from p to the polyline of a track.
double distance_to_track(const RobotTrack& r, const ViewMapping& v, PixelPoint p) {
  double best = 1e300;
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const PixelPoint a = v.world_to_pixel(r.samples[k].x, r.samples[k].y);
    const PixelPoint b =
        k + 1 < r.samples.size() ? v.world_to_pixel(r.samples[k + 1].x, r.samples[k + 1].y) : a;
    const double du = b.u - a.u, dv = b.v - a.v, len2 = du * du + dv * dv;
    const double f =
        len2 > 0 ? std::clamp(((p.u - a.u) * du + (p.v - a.v) * dv) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(p.u - (a.u + f * du), p.v - (a.v + f * dv)));
  }
  return best;
}

class TopDownRendererTest : public testing::TestModelTest {
 protected:
  RenderOptions opts(int w, int h) const {
    RenderOptions o;
    o.size = {w, h};
    return o;
  }
};

TEST_F(TopDownRendererTest, WritesAValidPngOfTheRequestedSize) {
  TopDownRenderer r(model_, opts(640, 480));
  const RenderedFrame f = r.render(testing::test_scene(), data_);
  ASSERT_EQ(f.image.width, 640);
  ASSERT_EQ(f.image.height, 480);
  const auto path = std::filesystem::temp_directory_path() /
                    ("garcia_render_size_" + std::to_string(::getpid()) + ".png");
  write_png(path.string(), f.image);
  const Image back = read_png(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(back.width, 640);
  EXPECT_EQ(back.height, 480);
  EXPECT_TRUE(back == f.image) << "the PNG does not hold the rendered pixels";
}

TEST_F(TopDownRendererTest, PixelsAlongEachPathHaveItsColour) {
  for (auto [size, samples] :
       {std::pair{ImageSize{640, 480}, 0}, std::pair{ImageSize{1280, 960}, 0},
        std::pair{ImageSize{640, 480}, 4}, std::pair{ImageSize{1280, 960}, 4}}) {
    RenderOptions o = opts(size.width, size.height);
    o.samples = samples;
    TopDownRenderer r(model_, o);
    const PathScene scene = testing::test_scene();
    const RenderedFrame f = r.render(scene, data_);
    const ViewMapping& v = f.layout.view;
    for (std::size_t i = 0; i < scene.robots.size(); ++i) {
      const Rgb8 want = palette_color(static_cast<int>(i));
      const auto route = testing::test_route(static_cast<int>(i));
      int checked = 0;
      for (std::size_t k = 0; k + 1 < route.size(); ++k) {
        const maps::GridSpec& g = scene.grid;
        const double x0 = g.cell_center_x(route[k].second), y0 = g.cell_center_y(route[k].first);
        const double x1 = g.cell_center_x(route[k + 1].second);
        const double y1 = g.cell_center_y(route[k + 1].first);
        // Leg interiors: clear of the start disc, the end arrow and the corner joins.
        for (double s = 0.2; s <= 0.8 + 1e-9; s += 0.05) {
          const PixelPoint p = v.world_to_pixel(x0 + s * (x1 - x0), y0 + s * (y1 - y0));
          EXPECT_EQ(pixel_at(f.image, p), want)
              << "robot " << i << " leg " << k << " at s=" << s << " (" << p.u << ", " << p.v
              << ") size " << size.width << "x" << size.height << " samples " << samples;
          ++checked;
        }
      }
      EXPECT_GE(checked, 13);
    }
  }
}

TEST_F(TopDownRendererTest, BackgroundFarFromPathsHasNoPathColour) {
  RenderOptions o = opts(640, 480);
  o.samples = 4;  // anti-aliased edges must not bleed path colours either
  TopDownRenderer r(model_, o);
  const PathScene scene = testing::test_scene();
  const RenderedFrame f = r.render(scene, data_);
  const ViewLayout& L = f.layout;
  const double keep_out = 6.0 * path_width_px(r.options());  // markers reach about 4 widths
  int checked = 0;
  for (int y = 0; y < f.image.height; y += 2) {
    for (int x = 0; x < L.legend.x; x += 2) {
      const PixelPoint p{x + 0.5, y + 0.5};
      bool near = false;
      for (const RobotTrack& t : scene.robots) near |= distance_to_track(t, L.view, p) < keep_out;
      if (near) continue;
      ++checked;
      for (std::size_t i = 0; i < scene.robots.size(); ++i) {
        ASSERT_GT(channel_gap(f.image.at(x, y), palette_color(static_cast<int>(i))), 24)
            << "pixel (" << x << ", " << y << ") far from every path has robot " << i
            << "'s colour";
      }
    }
  }
  EXPECT_GT(checked, 30000);
  // Outside the floor the page colour shows, not MuJoCo's black clear colour.
  EXPECT_EQ(f.image.at(1, f.image.height - 2), r.options().page);
}

TEST_F(TopDownRendererTest, StartEndAndTargetMarkersAndLegendAreDrawn) {
  TopDownRenderer r(model_, opts(1280, 960));
  const PathScene scene = testing::test_scene();
  const RenderedFrame f = r.render(scene, data_);
  const ViewMapping& v = f.layout.view;
  const double w = path_width_px(r.options());
  ASSERT_EQ(f.legend_swatches.size(), scene.robots.size());
  for (std::size_t i = 0; i < scene.robots.size(); ++i) {
    const Rgb8 col = palette_color(static_cast<int>(i));
    const PoseSample& a = scene.robots[i].samples.front();
    const PoseSample& b = scene.robots[i].samples.back();
    // Start disc: wider than the path, so a point beside the path start is in the disc.
    PixelPoint s = v.world_to_pixel(a.x, a.y);
    const double lead =
        std::atan2(scene.robots[i].samples[40].y - a.y, scene.robots[i].samples[40].x - a.x);
    const PixelPoint side{s.u + 1.3 * w * std::sin(lead), s.v + 1.3 * w * std::cos(lead)};
    EXPECT_EQ(pixel_at(f.image, side), col) << "start disc of robot " << i;
    // End arrow: its tip lies ahead of the final pose along the final heading, past the path.
    const PixelPoint e = v.world_to_pixel(b.x, b.y);
    const PixelPoint tip{e.u + 1.6 * w * std::cos(b.yaw), e.v - 1.6 * w * std::sin(b.yaw)};
    EXPECT_EQ(pixel_at(f.image, tip), col) << "end arrow of robot " << i;
    // Legend swatch in the robot's colour, name text (dark pixels) right of it.
    const PixelRect& sw = f.legend_swatches[i];
    ASSERT_TRUE(f.layout.legend.contains(sw.x, sw.y));
    EXPECT_EQ(f.image.at(sw.x + sw.width / 2, sw.y + sw.height / 2), col) << "swatch " << i;
    int dark = 0;
    for (int y = sw.y; y < sw.y + sw.height; ++y) {
      for (int x = sw.x + 2 * sw.width; x < f.layout.legend.x + f.layout.legend.width; ++x) {
        dark += channel_gap(f.image.at(x, y), {0, 0, 0}) < 90;
      }
    }
    EXPECT_GT(dark, 40) << "no legend text for robot " << i;
  }
  // Target 3 is nobody's: its ring (south side, clear of every path) has the target colour,
  // its centre does not.
  const maps::GridSpec& g = scene.grid;
  const PixelPoint c = v.world_to_pixel(g.cell_center_x(2), g.cell_center_y(5));
  const double ring_out = std::max(3.0 * w, 0.32 * g.square * v.pixels_per_metre);
  const double ring_mid = ring_out - std::max(2.0, 0.6 * w) / 2.0;
  EXPECT_EQ(pixel_at(f.image, {c.u, c.v + ring_mid}), r.options().target);
  EXPECT_GT(channel_gap(pixel_at(f.image, c), r.options().target), 60);
  // Its number label "3" sits in a box at the ring's upper right.
  int label_dark = 0;
  for (int y = static_cast<int>(c.v - ring_out - 40); y < c.v - 0.5 * ring_out; ++y) {
    for (int x = static_cast<int>(c.u + 0.72 * ring_out); x < c.u + ring_out + 30; ++x) {
      label_dark += channel_gap(f.image.at(x, y), r.options().text) < 60;
    }
  }
  EXPECT_GT(label_dark, 10) << "no number beside target 3";
}

TEST_F(TopDownRendererTest, ModelPassMatchesTheWorldToPixelMapping) {
  // The emissive blue tile is drawn by MuJoCo, not by the overlay: its pixels must land where
  // world_to_pixel puts its corners.
  TopDownRenderer r(model_, opts(1280, 960));
  const RenderedFrame f = r.render(testing::test_scene(), data_);
  int umin = 1 << 30, umax = -1, vmin = 1 << 30, vmax = -1;
  for (int y = 0; y < f.image.height; ++y) {
    for (int x = 0; x < f.layout.legend.x; ++x) {
      if (channel_gap(f.image.at(x, y), {0, 0, 255}) <= 40) {
        umin = std::min(umin, x), umax = std::max(umax, x);
        vmin = std::min(vmin, y), vmax = std::max(vmax, y);
      }
    }
  }
  ASSERT_GE(umax, 0) << "blue tile not found";
  const ViewMapping& v = f.layout.view;
  const double h = testing::kMarkerHalf;
  const PixelPoint nw = v.world_to_pixel(testing::kMarkerX - h, testing::kMarkerY + h);
  const PixelPoint se = v.world_to_pixel(testing::kMarkerX + h, testing::kMarkerY - h);
  EXPECT_NEAR(umin, nw.u, 1.5);
  EXPECT_NEAR(umax + 1, se.u, 1.5);
  EXPECT_NEAR(vmin, nw.v, 1.5);
  EXPECT_NEAR(vmax + 1, se.v, 1.5);
}

TEST_F(TopDownRendererTest, TrackedBodiesAreDrawnAtTheirPose) {
  TopDownRenderer r(model_, opts(1280, 960));
  const PathScene with = testing::test_scene(true);
  const PathScene without = testing::test_scene(false);
  const RenderedFrame a = r.render(with, data_);
  const RenderedFrame b = r.render(without, data_);
  const ViewMapping& v = a.layout.view;
  // Robot 2 ends facing East at the centre of cell (0, 4); a point 10 cm behind and 6 cm to
  // its left is on its body only when the body was moved there.
  const PoseSample& end = with.robots[2].samples.back();
  const PixelPoint p = v.world_to_pixel(end.x - 0.10, end.y + 0.06);
  const Rgb8 body = pixel_at(a.image, p);
  const Rgb8 floor = pixel_at(b.image, p);
  EXPECT_GT(channel_gap(body, floor), 20) << "robot body not moved to its final pose";
  EXPECT_LT(std::abs(int{body[0]} - int{body[2]}), 30) << "not the grey robot body";
}

TEST_F(TopDownRendererTest, RenderingTwiceGivesIdenticalPixels) {
  const PathScene scene = testing::test_scene();
  TopDownRenderer r(model_, opts(640, 480));
  const RenderedFrame a = r.render(scene, data_);
  const RenderedFrame b = r.render(scene, data_);
  EXPECT_TRUE(a.image == b.image);
  TopDownRenderer r2(model_, opts(640, 480));
  EXPECT_TRUE(r2.render(scene, data_).image == a.image) << "a second renderer differs";
}

TEST_F(TopDownRendererTest, OverlayOnlyRendererNeedsNoModel) {
  TopDownRenderer r(nullptr, opts(640, 480));
  const PathScene scene = testing::test_scene(false);
  const RenderedFrame f = r.render(scene);
  const PoseSample& p = scene.robots[0].samples[20];
  EXPECT_EQ(pixel_at(f.image, f.layout.view.world_to_pixel(p.x, p.y)), palette_color(0));
  // Cell (6, 8) is far from every path, target and label: nothing but the page shows there.
  const PixelPoint free =
      f.layout.view.world_to_pixel(scene.grid.cell_center_x(8), scene.grid.cell_center_y(6));
  EXPECT_EQ(pixel_at(f.image, free), r.options().page);
}

TEST_F(TopDownRendererTest, BadSizesAreRejectedWithAClearMessage) {
  for (ImageSize s :
       {ImageSize{0, 0}, ImageSize{-640, 480}, ImageSize{640, -1}, ImageSize{100000, 480},
        ImageSize{640, kMaxImageSide + 1}, ImageSize{kMinImageWidth - 1, 480}}) {
    try {
      TopDownRenderer r(model_, opts(s.width, s.height));
      ADD_FAILURE() << s.width << "x" << s.height << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(std::to_string(s.width)), std::string::npos);
    }
  }
  RenderOptions o = opts(640, 480);
  o.samples = 3;
  EXPECT_THROW(TopDownRenderer(model_, o), std::invalid_argument);
}

TEST_F(TopDownRendererTest, BadScenesAreRejected) {
  TopDownRenderer r(model_, opts(640, 480));
  PathScene s = testing::test_scene();
  s.targets.push_back({8, 0, ""});
  EXPECT_THROW(r.render(s, data_), std::invalid_argument);
  s = testing::test_scene();
  s.robots[1].body = "no_such_body";
  EXPECT_THROW(r.render(s, data_), std::invalid_argument);
  s = testing::test_scene();
  s.robots[0].samples[5].t = -1.0;
  EXPECT_THROW(r.render(s, data_), std::invalid_argument);
}

}  // namespace
}  // namespace garcia::render

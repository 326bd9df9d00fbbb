// A mission's marks (src/render/target_marks.*) on a real OSMesa + MuJoCo render: a served
// target's label swatch in the server's colour, a failed robot's path ending in a cross (no end
// arrow), a target appearing later absent from an early frame and present in a later one, the
// open/served/cancelled looks over time, and bad marks refused naming the field.
#include "render/target_marks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "render/path_overlay.h"
#include "render/top_down_renderer.h"
#include "render_test_scene.h"

namespace garcia::render {
namespace {

using testing::WarningTrap;

Rgb8 pixel_at(const Image& img, PixelPoint p) {
  return img.at(static_cast<int>(std::floor(p.u)), static_cast<int>(std::floor(p.v)));
}

int gap(Rgb8 a, Rgb8 b) {
  int d = 0;
  for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int{a[k]} - int{b[k]}));
  return d;
}

// Pixels within 10 of colour `col` on the left half of a target's ring band around c (the
// label sits upper right; the test paths reach the targets from the West or the South): the
// ring's radii as path_overlay.cc draws them for this picture.
int count_on_ring(const RenderedFrame& f, const RenderOptions& o, const maps::GridSpec& g, PixelPoint c,
                  Rgb8 col) {
  const double w = path_width_px(o);
  const double r_out = std::max(3.0 * w, 0.32 * g.square * f.layout.view.pixels_per_metre);
  const double r_in = r_out - std::max(2.0, 0.6 * w);
  int n = 0;
  for (int v = static_cast<int>(c.v - r_out); v <= static_cast<int>(c.v + r_out); ++v) {
    for (int u = static_cast<int>(c.u - r_out); u < static_cast<int>(c.u - w); ++u) {
      const double d = std::hypot(u + 0.5 - c.u, v + 0.5 - c.v);
      if (d < r_in + 0.5 || d > r_out - 0.5) continue;
      if (u >= 0 && v >= 0 && u < f.image.width && v < f.image.height &&
          gap(f.image.at(u, v), col) <= 10)
        ++n;
    }
  }
  return n;
}

// test_scene() with a mission's verdicts: t0 served by robot 0 when it arrives, t1 open, t2
// cancelled at 1 s, t3 appearing at 5 s (open). Robot 1 fails halfway up its last leg (North)
// when `fail` is set: its track ends there.
PathScene mission_scene(bool fail, double* fail_at = nullptr) {
  PathScene s = testing::test_scene();
  for (TargetMark& t : s.targets) t.judged = true;
  s.targets[0].served_s = s.robots[0].samples.back().t;
  s.targets[0].served_by = 0;
  s.targets[2].cancelled_s = 1.0;
  s.targets[3].appear_s = 5.0;
  if (fail) {
    std::vector<PoseSample>& r1 = s.robots[1].samples;
    // The last leg runs from row 5 to row 1 along column 7: fail where it crosses row 3.
    const double y3 = s.grid.cell_center_y(3);
    std::size_t k = 0;
    while (k < r1.size() && !(r1[k].y >= y3 && std::fabs(r1[k].yaw - M_PI / 2) < 1e-9)) ++k;
    EXPECT_LT(k, r1.size());
    r1.resize(k + 1);
    s.robots[1].failures.push_back({r1.back().t});
    if (fail_at != nullptr) *fail_at = r1.back().t;
  }
  return s;
}

class TargetMarksTest : public testing::TestModelTest {
 protected:
  RenderOptions opts() const {
    RenderOptions o;
    o.size = {800, 600};
    return o;
  }
};

TEST_F(TargetMarksTest, AServedTargetsLabelCarriesTheServersColourAndTheTime) {
  TopDownRenderer r(model_, opts());
  const PathScene scene = mission_scene(false);
  const RenderedFrame f = r.render(scene, data_);
  ASSERT_EQ(f.targets.size(), 4u);
  EXPECT_EQ(f.targets[0].look, TargetLook::kServed);
  EXPECT_EQ(f.targets[1].look, TargetLook::kOpen);
  EXPECT_EQ(f.targets[2].look, TargetLook::kCancelled);
  EXPECT_EQ(f.targets[3].look, TargetLook::kOpen);  // the final picture: everything appeared
  const PixelRect& sw = f.targets[0].swatch;
  ASSERT_GT(sw.width, 0);
  // The swatch lies in the label box, upper right of the ring, and is robot 0's colour.
  const PixelRect& box = f.targets[0].label;
  EXPECT_GE(sw.x, box.x);
  EXPECT_LE(sw.x + sw.width, box.x + box.width);
  EXPECT_GT(sw.x, f.targets[0].centre.u);
  EXPECT_LT(sw.y, f.targets[0].centre.v);
  EXPECT_EQ(pixel_at(f.image, {sw.x + sw.width / 2.0, sw.y + sw.height / 2.0}), palette_color(0));
  // The box is wider than the name alone: "t0 12.3 s" against "t0" (measured on the open t1).
  EXPECT_GT(box.width - sw.width, f.targets[1].label.width);
  // Only served targets get a swatch.
  for (int j = 1; j < 4; ++j) EXPECT_EQ(f.targets[static_cast<std::size_t>(j)].swatch.width, 0);
  // The cancelled ring is grey where the open one is dark.
  const RenderOptions& o = r.options();
  EXPECT_GT(count_on_ring(f, o, scene.grid, f.targets[2].centre, o.cancelled), 10);
  EXPECT_EQ(count_on_ring(f, o, scene.grid, f.targets[2].centre, o.target), 0);
  EXPECT_GT(count_on_ring(f, o, scene.grid, f.targets[1].centre, o.target), 10);
  EXPECT_EQ(count_on_ring(f, o, scene.grid, f.targets[1].centre, o.cancelled), 0);
}

TEST_F(TargetMarksTest, AFailedRobotsPathEndsInACrossOfItsColour) {
  TopDownRenderer r(model_, opts());
  double fail_at = 0;
  const PathScene failed = mission_scene(true, &fail_at);
  PathScene running = failed;
  running.robots[1].failures.clear();
  const RenderedFrame ff = r.render(failed, data_);
  const RenderedFrame fr = r.render(running, data_);
  const PoseSample& end = failed.robots[1].samples.back();
  ASSERT_DOUBLE_EQ(end.t, fail_at);
  const PixelPoint c = ff.layout.view.world_to_pixel(end.x, end.y);
  const double w = path_width_px(r.options());
  const Rgb8 col = palette_color(1);
  // On the cross's arms (diagonals, off the North-going path): its colour. Without the
  // failure the upper arms are floor (the end arrow's wide base covers the lower ones).
  for (double su : {-1.0, 1.0}) {
    for (double sv : {-1.0, 1.0}) {
      const PixelPoint arm{c.u + su * 1.5 * w, c.v + sv * 1.5 * w};
      EXPECT_EQ(pixel_at(ff.image, arm), col) << "cross arm " << su << ", " << sv;
      if (sv < 0) {
        EXPECT_NE(pixel_at(fr.image, arm), col) << "no cross without a failure";
      }
    }
  }
  // Straight ahead (North, up in the picture) the running robot's end arrow, which a failed
  // robot does not get.
  const PixelPoint ahead{c.u, c.v - 1.2 * w};
  EXPECT_EQ(pixel_at(fr.image, ahead), col) << "the end arrow";
  EXPECT_NE(pixel_at(ff.image, ahead), col) << "a failed robot ends in its cross, not an arrow";
}

TEST_F(TargetMarksTest, ARecoveredRobotKeepsItsCrossAndItsPathGoesOn) {
  TopDownRenderer r(model_, opts());
  PathScene s = testing::test_scene();
  const PoseSample mid = s.robots[1].samples[s.robots[1].samples.size() / 2];
  s.robots[1].failures.push_back({mid.t, mid.t + 0.5});
  const RenderedFrame f = r.render(s, data_);
  const RenderedFrame plain = r.render(testing::test_scene(), data_);
  const PixelPoint c = f.layout.view.world_to_pixel(mid.x, mid.y);
  const double w = path_width_px(r.options());
  int arms = 0, arms_plain = 0;
  for (double su : {-1.0, 1.0}) {
    for (double sv : {-1.0, 1.0}) {
      const PixelPoint arm{c.u + su * 1.5 * w, c.v + sv * 1.5 * w};
      arms += pixel_at(f.image, arm) == palette_color(1);
      arms_plain += pixel_at(plain.image, arm) == palette_color(1);
    }
  }
  EXPECT_EQ(arms, 4) << "the cross at the failure point";
  EXPECT_LE(arms_plain, 2) << "a straight path covers two arms at most";
  EXPECT_FALSE(failed_at(s.robots[1], mid.t + 1.0));
  EXPECT_TRUE(failed_at(s.robots[1], mid.t + 0.25));
  // The end arrow is drawn at the track's end: the robot runs again.
  const PoseSample& end = s.robots[1].samples.back();
  const PixelPoint e = f.layout.view.world_to_pixel(end.x, end.y);
  EXPECT_EQ(pixel_at(f.image, {e.u, e.v - 1.2 * w}), palette_color(1));
}

TEST_F(TargetMarksTest, ATargetAppearingLaterIsAbsentEarlyAndPresentLater) {
  TopDownRenderer r(model_, opts());
  PathScene s = mission_scene(false);
  s.show_clock = true;
  const RenderedFrame early = r.render(s, data_, 2.0);
  const RenderedFrame later = r.render(s, data_, 8.0);
  const RenderOptions& o = r.options();
  EXPECT_EQ(early.targets[3].look, TargetLook::kHidden);
  EXPECT_EQ(early.targets[3].label.width, 0);
  EXPECT_EQ(count_on_ring(early, o, s.grid, early.targets[3].centre, o.target), 0)
      << "drawn before it appeared";
  EXPECT_EQ(later.targets[3].look, TargetLook::kOpen);
  EXPECT_GT(later.targets[3].label.width, 0);
  EXPECT_GT(count_on_ring(later, o, s.grid, later.targets[3].centre, o.target), 10)
      << "not drawn once it appeared";
  // t0 is open until robot 0 arrives, served from then on; t2 is open until its cancel.
  const double served = s.targets[0].served_s.value();
  EXPECT_EQ(r.render(s, data_, served - 1.0).targets[0].look, TargetLook::kOpen);
  EXPECT_EQ(r.render(s, data_, served).targets[0].look, TargetLook::kServed);
  EXPECT_EQ(early.targets[2].look, TargetLook::kCancelled);
  EXPECT_EQ(r.render(s, data_, 0.5).targets[2].look, TargetLook::kOpen);
}

TEST(TargetMarks, LooksAndTextsFollowTheTimes) {
  TargetMark t;
  EXPECT_EQ(target_look(t, 0.0), TargetLook::kPlain);
  EXPECT_EQ(target_text(t, "t0", TargetLook::kPlain), "t0");
  t.judged = true;
  t.appear_s = 3.0;
  t.served_s = 42.0;
  t.served_by = 1;
  EXPECT_EQ(target_look(t, 2.9), TargetLook::kHidden);
  EXPECT_EQ(target_look(t, 3.0), TargetLook::kOpen);
  EXPECT_EQ(target_look(t, 42.0), TargetLook::kServed);
  EXPECT_EQ(target_text(t, "t5", TargetLook::kServed), "t5 42.0 s");
  EXPECT_EQ(target_text(t, "t5", TargetLook::kOpen), "t5 open");
  EXPECT_EQ(target_text(t, "t5", TargetLook::kCancelled), "t5 cancelled");
}

TEST(TargetMarks, BadMarksAreRefusedNamingTheField) {
  auto message = [](const PathScene& s) {
    try {
      validate_scene(s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  PathScene s = testing::test_scene(false);
  s.targets[1].served_s = 3.0;
  s.targets[1].served_by = 7;
  EXPECT_NE(message(s).find("targets[1].served_by: 7 is not a robot index (0..2)"),
            std::string::npos)
      << message(s);
  s = testing::test_scene(false);
  s.targets[2].appear_s = std::nan("");
  EXPECT_NE(message(s).find("targets[2] has a time"), std::string::npos) << message(s);
  s = testing::test_scene(false);
  s.robots[0].failures.push_back({5.0, 4.0});
  EXPECT_NE(message(s).find("failures[0]: at_s must be finite and recovered_s after it"),
            std::string::npos)
      << message(s);
  s = testing::test_scene(false);
  s.robots[0].failures = {{5.0, 8.0}, {7.0}};
  EXPECT_NE(message(s).find("failures[1] fails at 7"), std::string::npos) << message(s);
}

}  // namespace
}  // namespace garcia::render

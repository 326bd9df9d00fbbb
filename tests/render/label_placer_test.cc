// Target labels (src/render/label_placer.*): the placer's trial order, keep-out boxes and
// rings, and on a real OSMesa render of a 100-robot, 100-target crowd: label boxes pairwise
// disjoint, inside the map's panel, clear of the legend, and nearly every target labelled.
#include "render/label_placer.h"

#include <gtest/gtest.h>

#include <string>
#include <tuple>

#include "render/top_down_renderer.h"
#include "render_test_scene.h"

namespace garcia::render {
namespace {

bool disjoint(const PixelRect& a, const PixelRect& b) {
  return a.x + a.width <= b.x || b.x + b.width <= a.x || a.y + a.height <= b.y ||
         b.y + b.height <= a.y;
}

bool inside(const PixelRect& in, const PixelRect& out) {
  return in.x >= out.x && in.y >= out.y && in.x + in.width <= out.x + out.width &&
         in.y + in.height <= out.y + out.height;
}

LabelGeometry geometry() {
  return {10.0, 1.0, 5.0, Box{0, 0, 200, 200}, {}, {}};
}

TEST(LabelPlacer, TheFirstLabelGoesUpperRightAndTheNextAvoidsIt) {
  // Two rings: the first label takes the first's upper right, the second's upper right would
  // overlap it, so it goes elsewhere.
  const std::vector<LabelRequest> req = {{{50, 50}, 20}, {{62, 30}, 20}};
  const auto at = place_labels(req, geometry());
  ASSERT_TRUE(at[0] && at[1]);
  EXPECT_DOUBLE_EQ(at[0]->u, 50 + 0.72 * 5.0);
  EXPECT_DOUBLE_EQ(at[0]->v, 50 - 0.72 * 5.0 - 10.0);
  EXPECT_FALSE(label_box(*at[0], 20, geometry()).overlaps(label_box(*at[1], 20, geometry())));
}

TEST(LabelPlacer, KeepOutBoxesRingsAndTheRegionAreRespected) {
  LabelGeometry g = geometry();
  g.keep_out.push_back({0, 0, 200, 45});  // everything above the ring's centre
  const std::vector<LabelRequest> req = {{{100, 50}, 20}, {{112, 62}, 5}};
  const auto at = place_labels(req, g);
  ASSERT_TRUE(at[0]);
  const Box b = label_box(*at[0], 20, g);
  EXPECT_GE(b.v0, 45.0) << "placed in the keep-out band";
  const Box ring{112 - 4.5, 62 - 4.5, 112 + 4.5, 62 + 4.5};
  EXPECT_FALSE(b.overlaps(ring)) << "placed over the other ring";
  // A ring in a corner of a region too small for any label: left out, not placed outside.
  g.region = Box{0, 0, 12, 12};
  g.keep_out.clear();
  EXPECT_FALSE(place_labels({{{6, 6}, 20}}, g)[0]);
}

TEST(LabelPlacer, AvoidBoxesAreLeftFreeWhereAnotherPlaceIsFree) {
  LabelGeometry g = geometry();
  const Box upper_right{55, 30, 80, 48};
  g.avoid.push_back(upper_right);
  const auto at = place_labels({{{50, 50}, 20}}, g);
  ASSERT_TRUE(at[0]);
  EXPECT_FALSE(label_box(*at[0], 20, g).overlaps(upper_right));
  // With every place avoided, the first one is taken anyway.
  g.avoid = {Box{0, 0, 200, 200}};
  const auto anyway = place_labels({{{50, 50}, 20}}, g);
  ASSERT_TRUE(anyway[0]);
  EXPECT_DOUBLE_EQ(anyway[0]->u, 50 + 0.72 * 5.0);
}

TEST(LabelPlacer, AFullRegionLeavesALabelOutRatherThanOverlapping) {
  // Twenty rings on one spot: at most the 16 trial places, each used once.
  std::vector<LabelRequest> req(20, LabelRequest{{100, 100}, 8});
  const auto at = place_labels(req, geometry());
  std::vector<Box> boxes;
  for (const auto& a : at) {
    if (a) boxes.push_back(label_box(*a, 8, geometry()));
  }
  EXPECT_LT(boxes.size(), req.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    for (std::size_t j = i + 1; j < boxes.size(); ++j) EXPECT_FALSE(boxes[i].overlaps(boxes[j]));
  }
}

class CrowdLabelsTest : public testing::TestModelTest {};

TEST_F(CrowdLabelsTest, ASmallMissionKeepsItsFullLabels) {
  TopDownRenderer r(model_, RenderOptions{.size = {800, 960}});
  const RenderedFrame f = r.render(testing::crowd_scene(4, 10, 8, 3));
  EXPECT_TRUE(f.full_labels);
  for (const TargetPlace& t : f.targets) EXPECT_GT(t.swatch.width, 0) << "no server's square";
}

TEST_F(CrowdLabelsTest, HundredTargetsGetDisjointLabelsInsideTheMap) {
  // At least 95 of 100 labelled (measured 99 and 100); 200 targets on 10-pixel cells leave room
  // for about half (110).
  for (auto [n, size, percent] :
       {std::tuple{100, ImageSize{800, 960}, 95}, std::tuple{100, ImageSize{1280, 960}, 95},
        std::tuple{200, ImageSize{800, 960}, 50}}) {
    TopDownRenderer r(model_, RenderOptions{.size = size});
    const PathScene scene = testing::crowd_scene(n, 40, 40, 7);
    const RenderedFrame f = r.render(scene);
    std::vector<PixelRect> boxes;
    for (const TargetPlace& t : f.targets) {
      if (t.label.width > 0) boxes.push_back(t.label);
    }
    EXPECT_FALSE(f.full_labels) << "numbers only: the verdicts' labels cannot all fit";
    const PixelRect image{0, 0, size.width, size.height};
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      EXPECT_TRUE(inside(boxes[i], image));
      EXPECT_TRUE(disjoint(boxes[i], f.layout.legend)) << "label " << i << " on the legend";
      EXPECT_TRUE(disjoint(boxes[i], f.layout.title)) << "label " << i << " on the title";
      for (std::size_t j = i + 1; j < boxes.size(); ++j) {
        EXPECT_TRUE(disjoint(boxes[i], boxes[j])) << "labels " << i << " and " << j << " overlap";
      }
    }
    EXPECT_GE(boxes.size() * 100, static_cast<std::size_t>(n * percent)) << "too many left out";
  }
}

TEST_F(CrowdLabelsTest, EveryFrameOfACrowdLabelsItsTargetsTheSameWay) {
  TopDownRenderer r(model_, RenderOptions{.size = {800, 960}});
  const PathScene scene = testing::crowd_scene(100, 40, 40, 7);
  const RenderedFrame early = r.render(scene, nullptr, 2.0);  // nothing served yet
  const RenderedFrame last = r.render(scene);
  EXPECT_FALSE(early.full_labels);
  EXPECT_FALSE(last.full_labels);
  for (std::size_t i = 0; i < scene.targets.size(); ++i) {
    EXPECT_EQ(early.targets[i].label.x, last.targets[i].label.x) << "target " << i;
    EXPECT_EQ(early.targets[i].label.y, last.targets[i].label.y) << "target " << i;
  }
  EXPECT_EQ(early.layout.legend.y, last.layout.legend.y);
}

}  // namespace
}  // namespace garcia::render

// Frame sequences: file names, count and timing, growing paths, the last frame equal to the
// final picture, and the MP4 step with and without an ffmpeg.
#include "render/frame_sequence.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "render/mp4_encoder.h"
#include "render/png_io.h"
#include "render_test_scene.h"

namespace garcia::render {
namespace {

namespace fs = std::filesystem;

class FrameSequenceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("garcia_frames_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    model_ = testing::load_test_model();
    ASSERT_NE(model_, nullptr);
  }
  void TearDown() override {
    if (model_) mj_deleteModel(model_);
    fs::remove_all(dir_);
    EXPECT_TRUE(testing::WarningTrap::warnings().empty());
  }
  testing::WarningTrap trap_;
  fs::path dir_;
  mjModel* model_ = nullptr;
};

TEST_F(FrameSequenceTest, WritesNumberedFramesWithGrowingPaths) {
  RenderOptions o;
  o.size = {320, 240};
  TopDownRenderer r(model_, o);
  PathScene scene = testing::test_scene();
  double end = 0;
  for (const RobotTrack& t : scene.robots) end = std::max(end, t.samples.back().t);
  FrameSequenceOptions fo;
  fo.dir = (dir_ / "frames").string();
  fo.fps = 0.5;
  const FrameSequenceReport rep = render_frame_sequence(r, scene, nullptr, fo);
  const int expected = static_cast<int>(std::ceil(end * 0.5 - 1e-9)) + 1;
  EXPECT_EQ(rep.frames, expected);
  EXPECT_DOUBLE_EQ(rep.end, end);
  EXPECT_FALSE(rep.mp4_written);
  for (int k = 0; k < expected; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", k);
    EXPECT_TRUE(fs::is_regular_file(dir_ / "frames" / name)) << name;
  }
  EXPECT_FALSE(fs::exists(dir_ / "frames" / "frame_99999.png"));
  // Frame 0: robot 0 has not left its start, so the middle of its first leg is bare floor;
  // the last frame is exactly the final picture.
  const Image first = read_png((dir_ / "frames" / "frame_00000.png").string());
  const Image last =
      read_png((dir_ / "frames" /
                ("frame_" + std::string(4 - std::to_string(expected - 1).size(), '0') + "0" +
                 std::to_string(expected - 1) + ".png"))
                   .string());
  PathScene timed = scene;  // frames carry the clock; otherwise the last is the final picture
  timed.show_clock = true;
  const RenderedFrame final_frame = r.render(timed, nullptr, end);
  EXPECT_TRUE(last == final_frame.image);
  const maps::GridSpec& g = scene.grid;
  const PixelPoint mid =
      final_frame.layout.view.world_to_pixel(g.cell_center_x(0), g.cell_center_y(5));
  const int u = static_cast<int>(mid.u), v = static_cast<int>(mid.v);
  EXPECT_EQ(final_frame.image.at(u, v), palette_color(0));
  EXPECT_NE(first.at(u, v), palette_color(0));
}

TEST_F(FrameSequenceTest, RefusesBadRatesAndEndlessSequences) {
  RenderOptions o;
  o.size = {320, 240};
  TopDownRenderer r(model_, o);
  FrameSequenceOptions fo;
  fo.dir = dir_.string();
  fo.fps = 0.0;
  EXPECT_THROW(render_frame_sequence(r, testing::test_scene(), nullptr, fo), std::invalid_argument);
  fo.fps = 1000.0;
  fo.max_frames = 50;
  EXPECT_THROW(render_frame_sequence(r, testing::test_scene(), nullptr, fo), std::invalid_argument);
}

TEST_F(FrameSequenceTest, MakesAnMp4WhenFfmpegRunsAndCarriesOnWhenItDoesNot) {
  // A stand-in ffmpeg: records its arguments and writes the output file it was given last.
  fs::create_directories(dir_);
  const fs::path fake = dir_ / "fake-ffmpeg";
  std::ofstream(fake) << "#!/bin/sh\n"
                         "echo \"$@\" > \"$(dirname \"$0\")/args.txt\"\n"
                         "for last; do :; done\n"
                         "echo mp4 > \"$last\"\n";
  fs::permissions(fake, fs::perms::owner_all);
  const fs::path failing = dir_ / "failing-ffmpeg";
  std::ofstream(failing) << "#!/bin/sh\necho broken >&2\nexit 3\n";
  fs::permissions(failing, fs::perms::owner_all);

  RenderOptions o;
  o.size = {320, 240};
  TopDownRenderer r(model_, o);
  FrameSequenceOptions fo;
  fo.dir = (dir_ / "f").string();
  fo.fps = 0.25;
  fo.mp4 = (dir_ / "episode.mp4").string();
  fo.ffmpeg = fake.string();
  EXPECT_TRUE(render_frame_sequence(r, testing::test_scene(), nullptr, fo).mp4_written);
  EXPECT_TRUE(fs::is_regular_file(dir_ / "episode.mp4"));
  std::ifstream args(dir_ / "args.txt");
  std::string line;
  std::getline(args, line);
  EXPECT_NE(line.find("-framerate 0.25"), std::string::npos) << line;
  EXPECT_NE(line.find((dir_ / "f" / "frame_%05d.png").string()), std::string::npos) << line;
  EXPECT_NE(line.find("yuv420p"), std::string::npos) << line;

  fo.mp4 = (dir_ / "failed.mp4").string();
  fo.ffmpeg = failing.string();
  EXPECT_FALSE(render_frame_sequence(r, testing::test_scene(), nullptr, fo).mp4_written);
  std::ifstream log(dir_ / "failed.mp4.log");
  std::getline(log, line);
  EXPECT_EQ(line, "broken");

  fo.ffmpeg = "garcia-no-such-ffmpeg";
  const FrameSequenceReport rep = render_frame_sequence(r, testing::test_scene(), nullptr, fo);
  EXPECT_FALSE(rep.mp4_written);
  EXPECT_GT(rep.frames, 1);
}

// The real ffmpeg (a Debian package that scripts/deps.sh installs): the MP4 has one video
// frame per PNG frame, at the frames' size, as ffprobe reads it back.
TEST_F(FrameSequenceTest, TheRealFfmpegWritesAnMp4WithEveryFrameAtTheFrameSize) {
  ASSERT_TRUE(find_program("ffmpeg").has_value()) << "ffmpeg missing: run scripts/deps.sh";
  ASSERT_TRUE(find_program("ffprobe").has_value()) << "ffprobe missing: run scripts/deps.sh";
  fs::create_directories(dir_);
  RenderOptions o;
  o.size = {320, 240};
  TopDownRenderer r(model_, o);
  FrameSequenceOptions fo;
  fo.dir = (dir_ / "real").string();
  fo.fps = 0.5;
  fo.mp4 = (dir_ / "real.mp4").string();
  const FrameSequenceReport rep = render_frame_sequence(r, testing::test_scene(), nullptr, fo);
  ASSERT_TRUE(rep.mp4_written);
  ASSERT_GT(rep.frames, 3);
  const std::string cmd =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height -of csv=p=0 '" +
      fo.mp4 + "'";
  FILE* p = ::popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[256] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, p);
  ASSERT_EQ(::pclose(p), 0) << buf;
  EXPECT_EQ(std::string(buf, n), "320,240," + std::to_string(rep.frames) + "\n");
}

TEST(Mp4Encoder, FindsProgramsOnThePath) {
  EXPECT_TRUE(find_program("sh").has_value());
  EXPECT_FALSE(find_program("garcia-no-such-program").has_value());
  EXPECT_FALSE(find_program("").has_value());
  EXPECT_EQ(find_program("/bin/sh").value_or(""), "/bin/sh");
}

// Pixels of `rect` that differ between two frames of one size.
int differing_pixels(const Image& a, const Image& b, const PixelRect& rect) {
  int n = 0;
  for (int v = rect.y; v < rect.y + rect.height; ++v) {
    for (int u = rect.x; u < rect.x + rect.width; ++u) n += a.at(u, v) == b.at(u, v) ? 0 : 1;
  }
  return n;
}

// The right half of `rect` (where the clock is drawn in the title strip).
PixelRect right_half(PixelRect rect) {
  rect.x += rect.width / 2;
  rect.width -= rect.width / 2;
  return rect;
}

TEST_F(FrameSequenceTest, FramesShowTheSimulatedTimeInTheTitleStrip) {
  RenderOptions o;
  o.size = {480, 320};
  TopDownRenderer r(model_, o);
  PathScene scene = testing::test_scene();
  scene.title = "clock test";
  // Without the clock, the title strip is the same at any time.
  const RenderedFrame plain1 = r.render(scene, nullptr, 1.0);
  const RenderedFrame plain2 = r.render(scene, nullptr, 2.0);
  ASSERT_GT(plain1.layout.title.height, 0);
  EXPECT_EQ(differing_pixels(plain1.image, plain2.image, plain1.layout.title), 0);
  // With it, the right end of the strip changes with the time ("t = 1.0 s" vs "t = 2.0 s").
  scene.show_clock = true;
  const RenderedFrame a = r.render(scene, nullptr, 1.0);
  const RenderedFrame b = r.render(scene, nullptr, 2.0);
  EXPECT_GT(differing_pixels(a.image, b.image, right_half(a.layout.title)), 0);
  // The clock alone makes a title strip.
  scene.title.clear();
  EXPECT_GT(r.render(scene, nullptr, 1.0).layout.title.height, 0);
  // A sequence turns the clock on by itself: its first two frames differ in the strip.
  scene.show_clock = false;
  FrameSequenceOptions fo;
  fo.dir = (dir_ / "clock").string();
  fo.fps = 1.0;
  fo.end = 1.0;
  ASSERT_EQ(render_frame_sequence(r, scene, nullptr, fo).frames, 2);
  const Image f0 = read_png((dir_ / "clock" / "frame_00000.png").string());
  const Image f1 = read_png((dir_ / "clock" / "frame_00001.png").string());
  scene.show_clock = true;
  const PixelRect strip = right_half(r.render(scene, nullptr, 0.0).layout.title);
  EXPECT_GT(differing_pixels(f0, f1, strip), 0);
}

}  // namespace
}  // namespace garcia::render

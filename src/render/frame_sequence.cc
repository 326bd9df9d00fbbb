#include "render/frame_sequence.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "core/log.h"
#include "render/mp4_encoder.h"
#include "render/png_io.h"

namespace garcia::render {

FrameWriter::FrameWriter(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_)) {
    throw std::runtime_error("cannot create frame directory '" + dir_ + "': " + ec.message());
  }
}

std::string FrameWriter::write(const Image& img) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", count_);
  const std::string path = (std::filesystem::path(dir_) / name).string();
  write_png(path, img);
  ++count_;
  return path;
}

std::string FrameWriter::pattern() const {
  return (std::filesystem::path(dir_) / "frame_%05d.png").string();
}

FrameSequenceReport render_frame_sequence(TopDownRenderer& renderer, const PathScene& scene,
                                          const mjData* data, const FrameSequenceOptions& opts) {
  if (!(opts.fps > 0.0) || !std::isfinite(opts.fps)) {
    throw std::invalid_argument("frames: fps must be a positive number (got " +
                                std::to_string(opts.fps) + ")");
  }
  double end = opts.end;
  if (end < opts.start) {
    end = opts.start;
    for (const RobotTrack& r : scene.robots) {
      if (!r.samples.empty()) end = std::max(end, r.samples.back().t);
    }
  }
  const double span = end - opts.start;
  // Frames at start + k/fps strictly before end, then one exactly at end.
  const long n_regular = static_cast<long>(std::ceil(span * opts.fps - 1e-9));
  const long total = n_regular + 1;
  if (total > opts.max_frames) {
    throw std::invalid_argument("frames: " + std::to_string(total) + " frames for " +
                                std::to_string(span) + " s at " + std::to_string(opts.fps) +
                                " fps exceed the limit of " + std::to_string(opts.max_frames) +
                                "; lower the frame rate");
  }
  FrameWriter writer(opts.dir);
  PathScene timed = scene;  // every frame shows the simulated time it was drawn at
  timed.show_clock = true;
  for (long k = 0; k < total; ++k) {
    const double t = k < n_regular ? opts.start + static_cast<double>(k) / opts.fps : end;
    writer.write(renderer.render(timed, data, t).image);
  }
  FrameSequenceReport rep{writer.count(), opts.start, end, false};
  GARCIA_LOG(kInfo, "render") << "wrote " << rep.frames << " frames to " << opts.dir;
  if (!opts.mp4.empty()) {
    Mp4Options mo;
    mo.ffmpeg = opts.ffmpeg;
    mo.fps = opts.fps;
    rep.mp4_written = encode_mp4(writer.pattern(), opts.mp4, mo);
  }
  return rep;
}

}  // namespace garcia::render

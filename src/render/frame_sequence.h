// Frame sequences of an episode: PNG files frame_00000.png, frame_00001.png, ... in a
// directory, rendered at a fixed simulated frame rate, plus an MP4 when ffmpeg is installed.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "render/image.h"
#include "render/path_scene.h"
#include "render/top_down_renderer.h"

namespace garcia::render {

// Writes numbered PNG frames into a directory (created if missing).
class FrameWriter {
 public:
  explicit FrameWriter(std::string dir);  // throws std::runtime_error if dir cannot be made
  std::string write(const Image& img);    // writes the next frame; returns its path
  int count() const { return count_; }    // frames written so far
  std::string pattern() const;            // printf pattern of the names, for ffmpeg

 private:
  std::string dir_;  // target directory
  int count_ = 0;    // next frame number
};

struct FrameSequenceOptions {
  std::string dir;                // where the frames go
  double fps = 10.0;              // frames per simulated second
  double start = 0.0;             // simulated time of the first frame
  double end = -1.0;              // time of the last frame; < start: the tracks' last sample
  int max_frames = 20000;         // refuse longer sequences (lower fps instead)
  std::string mp4;                // MP4 to make from the frames; empty: none
  std::string ffmpeg = "ffmpeg";  // program for the MP4
};

struct FrameSequenceReport {
  int frames = 0;            // PNG files written
  double start = 0.0;        // time of the first frame
  double end = 0.0;          // time of the last frame
  bool mp4_written = false;  // false when no MP4 was asked for or ffmpeg was missing/failed
};

// Renders the scene at start, start + 1/fps, ..., end (the last frame exactly at end) with
// paths growing over time, targets as they stood at each frame's time (target_marks.h: shown
// from appear_s, open, served, cancelled) and the simulated time in the title strip
// (PathScene::show_clock). Throws std::invalid_argument for a bad fps or too many frames.
FrameSequenceReport render_frame_sequence(TopDownRenderer& renderer, const PathScene& scene,
                                          const mjData* data, const FrameSequenceOptions& opts);

}  // namespace garcia::render

// MP4 from a PNG frame sequence through an external ffmpeg, when one is installed. A missing
// or failing ffmpeg is logged and reported, never thrown: the frames are the product.
#pragma once

#include <optional>
#include <string>

namespace garcia::render {

// Full path of an executable: `name` itself when it contains '/', else the first match on
// $PATH. nullopt when there is none.
std::optional<std::string> find_program(const std::string& name);

struct Mp4Options {
  std::string ffmpeg = "ffmpeg";  // program name or path
  double fps = 10.0;              // frames per second of the video
  std::string log_path;           // ffmpeg's output goes here; empty: "<out>.log"
};

// Runs ffmpeg on frames named by the printf pattern (e.g. "dir/frame_%05d.png") into out_mp4
// (H.264, yuv420p, odd sizes padded to even). Returns true when ffmpeg exited with status 0
// and the file exists; otherwise logs why (not found, exit status, log file) and returns false.
bool encode_mp4(const std::string& frame_pattern, const std::string& out_mp4,
                const Mp4Options& opts = {});

}  // namespace garcia::render

#include "episode/progress_line.h"

#include <unistd.h>

#include <cstdio>

namespace garcia::episode {

ProgressLine::ProgressLine(bool enabled, std::chrono::milliseconds plain_every)
    : active_(enabled), terminal_(::isatty(STDERR_FILENO) == 1), plain_every_(plain_every) {}

ProgressLine::~ProgressLine() {
  finish();
}

void ProgressLine::update(const std::string& text) {
  if (!active_) return;
  if (!terminal_) {
    const auto now = std::chrono::steady_clock::now();
    if (printed_plain_ && now - last_plain_ < plain_every_) return;
    last_plain_ = now;
    printed_plain_ = true;
    std::fprintf(stderr, "%s\n", text.c_str());
    std::fflush(stderr);
    return;
  }
  std::string line = "\r" + text;
  if (text.size() < width_) line.append(width_ - text.size(), ' ');
  width_ = text.size();
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressLine::finish() {
  if (!active_ || !terminal_ || !drawn_) return;
  std::fputs("\n", stderr);
  std::fflush(stderr);
  drawn_ = false;
  width_ = 0;
}

}  // namespace garcia::episode

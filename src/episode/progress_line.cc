#include "episode/progress_line.h"

#include <unistd.h>

#include "core/log.h"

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
    write_plain_line(text);
    return;
  }
  set_status_line(text);  // log lines from other threads are written above it
  drawn_ = true;
}

void ProgressLine::finish() {
  if (!active_ || !terminal_ || !drawn_) return;
  end_status_line();
  drawn_ = false;
}

}  // namespace garcia::episode

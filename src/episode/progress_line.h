// A one-line progress display. On a terminal it is the log's status line (core/log.h: rewritten
// with '\r', log lines go above it, never into it); when stderr is not a
// terminal (a log file, CI) it prints a plain line at most every `plain_every` of wall time, so
// a long run still shows it is alive. Disabled (--quiet): silent.
#pragma once

#include <chrono>
#include <string>

namespace garcia::episode {

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled,
                        std::chrono::milliseconds plain_every = std::chrono::seconds(5));
  ~ProgressLine();                         // finish()
  bool active() const { return active_; }  // drawing at all
  void update(const std::string& text);    // replace the line (terminal) or maybe print it
  void finish();                           // end the line (newline) if one was drawn

 private:
  bool active_ = false;                                 // enabled
  bool terminal_ = false;                               // stderr is a terminal: rewrite in place
  bool drawn_ = false;                                  // something is on the line (terminal)
  std::chrono::milliseconds plain_every_;               // not a terminal: between lines
  std::chrono::steady_clock::time_point last_plain_{};  // when the last plain line went out
  bool printed_plain_ = false;                          // any plain line yet
};

}  // namespace garcia::episode

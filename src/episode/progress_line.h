// A one-line progress display that rewrites itself with '\r' on a terminal, and is silent
// when stderr is not a terminal or when disabled (--quiet).
#pragma once

#include <string>

namespace garcia::episode {

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled);     // enabled only if also stderr is a terminal
  ~ProgressLine();                         // finish()
  bool active() const { return active_; }  // drawing at all
  void update(const std::string& text);    // replace the line
  void finish();                           // end the line (newline) if one was drawn

 private:
  bool active_ = false;    // enabled and a terminal
  bool drawn_ = false;     // something is on the line
  std::size_t width_ = 0;  // length of the last text (to blank leftovers)
};

}  // namespace garcia::episode

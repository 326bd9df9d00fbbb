// Minimal thread-safe logging to stderr with levels. One line per call, never interleaved.
#pragma once

#include <sstream>
#include <string>
#include <string_view>

namespace garcia {

enum class LogLevel { kDebug = 0, kInfo = 1, kWarn = 2, kError = 3, kOff = 4 };  // severity

void set_log_level(LogLevel level);                       // lines below this level are discarded
LogLevel log_level();                                     // the current threshold
bool parse_log_level(std::string_view s, LogLevel* out);  // "debug|info|warn|error|off"
void log_line(LogLevel level, std::string_view component, std::string_view text);  // emit one

// A status line at the bottom of a terminal (progress): log lines are written above it (the
// status is blanked, the log line printed, the status drawn again), so they never break into it.
void set_status_line(std::string_view text);   // draw or replace it (stderr should be a terminal)
void end_status_line();                        // leave the last status on its own line
void write_plain_line(std::string_view text);  // one whole line to stderr, under the log's lock

// Stream-style helper: GARCIA_LOG(kWarn, "net") << "rejected: " << reason;
class LogStream {
 public:
  LogStream(LogLevel level, std::string_view component) : level_(level), component_(component) {}
  ~LogStream() { log_line(level_, component_, os_.str()); }
  template <typename T>
  LogStream& operator<<(const T& v) {
    os_ << v;
    return *this;
  }

 private:
  LogLevel level_;         // severity of this line
  std::string component_;  // which part of the program speaks
  std::ostringstream os_;  // the text being built
};

}  // namespace garcia

#define GARCIA_LOG(level, component)                       \
  if (::garcia::LogLevel::level < ::garcia::log_level()) { \
  } else                                                   \
    ::garcia::LogStream(::garcia::LogLevel::level, component)

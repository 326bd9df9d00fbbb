#include "core/log.h"

#include <atomic>
#include <cstdio>
#include <mutex>
#include <string>

namespace garcia {
namespace {
std::atomic<LogLevel> g_level{LogLevel::kInfo};
std::mutex g_mutex;
std::string g_status;         // the status line drawn now (guarded by g_mutex)
bool g_status_drawn = false;  // it is on the terminal's last line

// Blanks the drawn status and returns the cursor to column 0 (g_mutex held).
void erase_status() {
  if (!g_status_drawn) return;
  std::fputc('\r', stderr);
  for (std::size_t i = 0; i < g_status.size(); ++i) std::fputc(' ', stderr);
  std::fputc('\r', stderr);
}

// Draws g_status at column 0 (g_mutex held).
void draw_status() {
  std::fputc('\r', stderr);
  std::fputs(g_status.c_str(), stderr);
  g_status_drawn = true;
}
const char* name_of(LogLevel l) {
  switch (l) {
    case LogLevel::kDebug:
      return "debug";
    case LogLevel::kInfo:
      return "info";
    case LogLevel::kWarn:
      return "warn";
    case LogLevel::kError:
      return "error";
    case LogLevel::kOff:
      return "off";
  }
  return "?";
}
}  // namespace

void set_log_level(LogLevel level) {
  g_level.store(level);
}
LogLevel log_level() {
  return g_level.load();
}

bool parse_log_level(std::string_view s, LogLevel* out) {
  for (LogLevel l :
       {LogLevel::kDebug, LogLevel::kInfo, LogLevel::kWarn, LogLevel::kError, LogLevel::kOff}) {
    if (s == name_of(l)) {
      *out = l;
      return true;
    }
  }
  return false;
}

void log_line(LogLevel level, std::string_view component, std::string_view text) {
  if (level < g_level.load()) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  erase_status();
  std::fprintf(stderr, "[%s] %.*s: %.*s\n", name_of(level), static_cast<int>(component.size()),
               component.data(), static_cast<int>(text.size()), text.data());
  if (g_status_drawn) draw_status();
  std::fflush(stderr);
}

void set_status_line(std::string_view text) {
  std::lock_guard<std::mutex> lock(g_mutex);
  erase_status();
  g_status.assign(text);
  draw_status();
  std::fflush(stderr);
}

void end_status_line() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_status_drawn) std::fputc('\n', stderr);
  g_status.clear();
  g_status_drawn = false;
  std::fflush(stderr);
}

void write_plain_line(std::string_view text) {
  std::lock_guard<std::mutex> lock(g_mutex);
  erase_status();
  std::fprintf(stderr, "%.*s\n", static_cast<int>(text.size()), text.data());
  if (g_status_drawn) draw_status();
  std::fflush(stderr);
}

}  // namespace garcia

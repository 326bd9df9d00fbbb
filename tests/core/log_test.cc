// The log's status line on a real pseudo-terminal: a log line written while a status is shown
// goes above it (the status blanked first, drawn again after), never into it.
#include "core/log.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cstdio>
#include <string>

namespace garcia {
namespace {

// Points stderr at the slave side of a new pty (output post-processing off, so bytes arrive
// as written) and reads what arrives on the master side.
class PtyStderr {
 public:
  PtyStderr() {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) return;
    const int slave = ::open(::ptsname(master_), O_RDWR | O_NOCTTY);
    if (slave < 0) return;
    termios t{};
    ::tcgetattr(slave, &t);
    t.c_oflag &= ~static_cast<tcflag_t>(OPOST);
    ::tcsetattr(slave, TCSANOW, &t);
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    ::dup2(slave, STDERR_FILENO);
    ::close(slave);
    ok_ = true;
  }
  ~PtyStderr() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
    }
    if (master_ >= 0) ::close(master_);
  }
  bool ok() const { return ok_; }
  // Everything written so far.
  std::string drain() {
    std::fflush(stderr);
    std::string out;
    char buf[4096];
    pollfd p{master_, POLLIN, 0};
    while (::poll(&p, 1, 200) > 0) {
      const ssize_t n = ::read(master_, buf, sizeof buf);
      if (n <= 0) break;
      out.append(buf, static_cast<std::size_t>(n));
    }
    return out;
  }

 private:
  int master_ = -1;
  int saved_ = -1;
  bool ok_ = false;
};

TEST(LogTest, LogLinesGoAboveTheStatusLineNeverIntoIt) {
  PtyStderr pty;
  ASSERT_TRUE(pty.ok());
  ASSERT_EQ(::isatty(STDERR_FILENO), 1);
  set_status_line("sim 1.0 of 300 s");
  log_line(LogLevel::kWarn, "net", "dropped a message");
  set_status_line("sim 2.0 of 300 s");
  end_status_line();
  log_line(LogLevel::kWarn, "net", "after the end");
  const std::string out = pty.drain();
  const std::string blank(std::string("sim 1.0 of 300 s").size(), ' ');
  // Status drawn; blanked to column 0 before the warning; the warning on a line of its own;
  // the status drawn again below it; replaced; left on its line; later lines plain.
  const std::string expected =
      "\rsim 1.0 of 300 s"
      "\r" +
      blank +
      "\r[warn] net: dropped a message\n"
      "\rsim 1.0 of 300 s"
      "\r" +
      blank +
      "\r\rsim 2.0 of 300 s"
      "\n"
      "[warn] net: after the end\n";
  EXPECT_EQ(out, expected);
}

TEST(LogTest, PlainLinesAreWholeLinesToo) {
  PtyStderr pty;
  ASSERT_TRUE(pty.ok());
  write_plain_line("sim 5.0 of 300 s");
  log_line(LogLevel::kWarn, "agent", "x");
  EXPECT_EQ(pty.drain(), "sim 5.0 of 300 s\n[warn] agent: x\n");
}

}  // namespace
}  // namespace garcia

// The framed channel between host and worker: fields round-trip, a truncated frame throws,
// and the host's reads stop at the deadline or at the peer's close.
#include "alloc/plugin_channel.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <stdexcept>

namespace garcia::alloc::channel {
namespace {

TEST(PluginChannel, FieldsRoundTrip) {
  Writer w;
  w.u8(7);
  w.i32(-5);
  w.f64(0.25);
  w.str("abc");
  const double d[] = {1.5, -2};
  w.f64s(d, 2);
  const int i[] = {3, -1, 4};
  w.i32s(i, 3);
  w.strs({"k", ""});
  Reader r(w.bytes());
  EXPECT_EQ(r.u8(), 7);
  EXPECT_EQ(r.i32(), -5);
  EXPECT_EQ(r.f64(), 0.25);
  EXPECT_EQ(r.str(), "abc");
  EXPECT_EQ(r.f64s(), (std::vector<double>{1.5, -2}));
  EXPECT_EQ(r.i32s(), (std::vector<int>{3, -1, 4}));
  EXPECT_EQ(r.strs(), (std::vector<std::string>{"k", ""}));
  EXPECT_THROW(r.u8(), std::runtime_error);  // nothing left
}

TEST(PluginChannel, ACountBeyondTheFrameThrows) {
  Writer w;
  w.u32(1000);  // claims 1000 doubles, carries none
  Reader r(w.bytes());
  EXPECT_THROW(r.f64s(), std::runtime_error);
}

TEST(PluginChannel, FramesCrossASocketAndReadsStopAtDeadlineOrClose) {
  int sv[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, sv), 0);
  ::fcntl(sv[0], F_SETFL, O_NONBLOCK);
  Writer w;
  w.str("hello");
  ASSERT_TRUE(write_frame(sv[1], w.bytes()));
  std::string got;
  const auto soon = [] { return std::chrono::steady_clock::now() + std::chrono::milliseconds(50); };
  ASSERT_EQ(read_frame_until(sv[0], &got, soon()), Io::kOk);
  EXPECT_EQ(Reader(got).str(), "hello");
  EXPECT_EQ(read_frame_until(sv[0], &got, soon()), Io::kTimeout);  // nothing sent
  ASSERT_EQ(write_frame_until(sv[0], w.bytes(), soon()), Io::kOk);
  ASSERT_TRUE(read_frame(sv[1], &got));
  EXPECT_EQ(Reader(got).str(), "hello");
  ::close(sv[1]);
  EXPECT_EQ(read_frame_until(sv[0], &got, soon()), Io::kClosed);
  ::close(sv[0]);
}

}  // namespace
}  // namespace garcia::alloc::channel

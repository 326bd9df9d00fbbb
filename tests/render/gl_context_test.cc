// The OSMesa context: made current on creation, a usable GL version and buffer limits, and
// several contexts in one thread can take turns.
#include "render/gl_context.h"

#include <gtest/gtest.h>

#include <string>

namespace garcia::render {
namespace {

TEST(OsmesaContext, IsCurrentAndReportsTheDriver) {
  OsmesaContext ctx;
  EXPECT_TRUE(ctx.is_current());
  const GlContextInfo& info = ctx.info();
  EXPECT_FALSE(info.version.empty());
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_GE(info.version[0], '2') << "need OpenGL 2 or newer, got " << info.version;
  EXPECT_GE(info.max_renderbuffer, 4096);
  EXPECT_GE(info.max_viewport[0], 4096);
}

TEST(OsmesaContext, ContextsTakeTurnsOnOneThread) {
  OsmesaContext a;
  OsmesaContext b;
  EXPECT_TRUE(b.is_current());
  EXPECT_FALSE(a.is_current());
  a.make_current();
  EXPECT_TRUE(a.is_current());
  EXPECT_FALSE(b.is_current());
}

}  // namespace
}  // namespace garcia::render

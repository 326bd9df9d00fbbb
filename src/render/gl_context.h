// An off-screen OpenGL context through OSMesa (software, no display, no X). RAII: the
// context is created current on the calling thread and destroyed with the object. OpenGL
// contexts belong to one thread at a time: use the object on the thread that made it, or call
// make_current() first.
#pragma once

#include <memory>
#include <string>

namespace garcia::render {

struct GlContextInfo {
  std::string version;           // GL_VERSION, e.g. "4.5 (Compatibility Profile) Mesa 22.3.6"
  std::string renderer;          // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  int max_renderbuffer = 0;      // GL_MAX_RENDERBUFFER_SIZE: largest off-screen buffer side
  int max_viewport[2] = {0, 0};  // GL_MAX_VIEWPORT_DIMS
};

class OsmesaContext {
 public:
  // Creates a compatibility-profile RGBA context with depth 24 and stencil 8 and makes it
  // current; throws std::runtime_error saying what failed (no OSMesa, no such profile, ...).
  OsmesaContext();
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  void make_current();                                 // binds this context to the calling thread
  bool is_current() const;                             // true when bound to the calling thread
  const GlContextInfo& info() const { return info_; }  // what the driver reported

 private:
  struct Impl;                  // OSMesa handle and its small default framebuffer
  std::unique_ptr<Impl> impl_;  // never null while the object lives
  GlContextInfo info_;          // filled at construction
};

}  // namespace garcia::render

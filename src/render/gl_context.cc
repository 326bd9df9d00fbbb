#include "render/gl_context.h"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <stdexcept>
#include <vector>

#include "core/log.h"

namespace garcia::render {
namespace {

// The default framebuffer is tiny: everything is drawn into MuJoCo's off-screen framebuffer
// object, whose size is set separately.
constexpr int kDefaultFramebufferSide = 16;

std::string gl_string(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

}  // namespace

struct OsmesaContext::Impl {
  OSMesaContext ctx = nullptr;                                     // the OSMesa context
  std::vector<unsigned char> buffer = std::vector<unsigned char>(  // its default framebuffer
      static_cast<std::size_t>(kDefaultFramebufferSide * kDefaultFramebufferSide * 4));
};

OsmesaContext::OsmesaContext() : impl_(std::make_unique<Impl>()) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_PROFILE,
                         OSMESA_COMPAT_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         1,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         5,
                         0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (impl_->ctx == nullptr) {
    throw std::runtime_error(
        "OSMesa could not create an OpenGL 1.5+ compatibility-profile context with a 24-bit "
        "depth and 8-bit stencil buffer (is Mesa's libOSMesa installed, e.g. the Debian "
        "package libosmesa6? MESA_DEBUG=1 prints Mesa's reason)");
  }
  make_current();
  info_.version = gl_string(GL_VERSION);
  info_.renderer = gl_string(GL_RENDERER);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &info_.max_renderbuffer);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, info_.max_viewport);
  GARCIA_LOG(kDebug, "render") << "OSMesa context: GL " << info_.version << " on "
                               << info_.renderer;
}

OsmesaContext::~OsmesaContext() {
  if (OSMesaGetCurrentContext() == impl_->ctx) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(impl_->ctx);
}

void OsmesaContext::make_current() {
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE,
                         kDefaultFramebufferSide, kDefaultFramebufferSide)) {
    throw std::runtime_error("OSMesa could not make its OpenGL context current on this thread");
  }
}

bool OsmesaContext::is_current() const {
  return OSMesaGetCurrentContext() == impl_->ctx;
}

}  // namespace garcia::render

#include "render/top_down_renderer.h"

#define GL_GLEXT_PROTOTYPES 1  // glBindFramebuffer, glBlitFramebuffer (exported by OSMesa)
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

#include "render/gl_context.h"
#include "render/mj_text.h"
#include "render/overlay_painter.h"
#include "render/path_overlay.h"
#include "render/render_size.h"

namespace garcia::render {
namespace {

// Font scale for the picture height: MuJoCo's fonts are bitmaps of a fixed pixel size.
int font_scale_for(ImageSize size) {
  if (size.height <= 600) return mjFONTSCALE_100;
  if (size.height <= 1100) return mjFONTSCALE_150;
  if (size.height <= 1600) return mjFONTSCALE_200;
  return mjFONTSCALE_300;
}

// A crowded scene (more than 24 robots or targets) gets the next smaller font, down to
// MuJoCo's 100%: its many labels and legend entries are short numbers.
int font_scale_for(ImageSize size, const PathScene& scene) {
  constexpr std::size_t kCrowd = 24;
  const int base = font_scale_for(size);
  const bool crowded = scene.robots.size() > kCrowd || scene.targets.size() > kCrowd;
  return crowded ? std::max<int>(mjFONTSCALE_100, base - 50) : base;
}

// An empty model, for overlay-only renderers: mjr_makeContext needs one for its fonts.
mjModel* empty_model() {
  static const char kXml[] = "<mujoco model=\"empty\"/>";
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  mj_makeEmptyFileVFS(&vfs, "empty.xml", static_cast<int>(sizeof kXml - 1));
  const int i = mj_findFileVFS(&vfs, "empty.xml");
  std::memcpy(vfs.filedata[i], kXml, sizeof kXml - 1);
  char err[512] = "";
  mjModel* m = mj_loadXML("empty.xml", &vfs, err, sizeof err);
  mj_deleteVFS(&vfs);
  if (m == nullptr) throw std::runtime_error(std::string("render: empty model: ") + err);
  return m;
}

// Places body `name`'s free joint at the pose (x, y, yaw), keeping its height; no-op for a
// body without a free joint (asserted in debug builds: the caller named the wrong body).
void place_body(const mjModel* m, mjData* d, const std::string& name, const PoseSample& p) {
  const int b = mj_name2id(m, mjOBJ_BODY, name.c_str());
  if (b < 0) {
    throw std::invalid_argument("render: robot body '" + name + "' is not in the model");
  }
  const int j = m->body_jntadr[b];
  if (j < 0 || m->jnt_type[j] != mjJNT_FREE) {
    throw std::invalid_argument("render: robot body '" + name +
                                "' has no free joint to place it with");
  }
  mjtNum* q = d->qpos + m->jnt_qposadr[j];
  q[0] = p.x;
  q[1] = p.y;
  q[3] = std::cos(p.yaw / 2.0);
  q[4] = 0.0;
  q[5] = 0.0;
  q[6] = std::sin(p.yaw / 2.0);
}

// Resolves the multisampled buffer, reads it as RGBA and composites it over the page colour:
// MuJoCo clears to transparent black and every drawn pixel gets alpha 1, so alpha is the
// coverage (fractional on anti-aliased edges). Rows are flipped: GL's first row is the bottom.
Image read_back(const mjrContext& con, ImageSize size, Rgb8 page, std::vector<std::uint8_t>& rgba) {
  GLuint src = con.offFBO;
  if (con.offSamples > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, con.offFBO);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, con.offFBO_r);
    glBlitFramebuffer(0, 0, size.width, size.height, 0, 0, size.width, size.height,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    src = con.offFBO_r;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, src);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  const std::size_t n =
      static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height);
  rgba.resize(n * 4);  // kept between frames: no fresh pages per frame
  glReadPixels(0, 0, size.width, size.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, con.offFBO);

  Image img;
  img.width = size.width;
  img.height = size.height;
  img.rgb.resize(n * 3);
  for (int y = 0; y < size.height; ++y) {
    const std::uint8_t* in =
        rgba.data() + static_cast<std::size_t>(size.height - 1 - y) * size.width * 4;
    std::uint8_t* o = img.rgb.data() + static_cast<std::size_t>(y) * size.width * 3;
    for (int x = 0; x < size.width; ++x, in += 4, o += 3) {
      if (in[3] == 255) {  // drawn: most pixels
        o[0] = in[0], o[1] = in[1], o[2] = in[2];
      } else if (in[3] == 0) {  // nothing drawn
        o[0] = page[0], o[1] = page[1], o[2] = page[2];
      } else {  // an anti-aliased edge over nothing
        const unsigned empty = 255u - in[3];
        for (std::size_t c = 0; c < 3; ++c) {
          const unsigned v = in[c] + (empty * page[c] + 127u) / 255u;
          o[c] = static_cast<std::uint8_t>(v > 255u ? 255u : v);
        }
      }
    }
  }
  return img;
}

}  // namespace

struct TopDownRenderer::Impl {
  RenderOptions opts;              // validated
  OsmesaContext gl;                // made first, destroyed last
  mjModel* model = nullptr;        // private copy with the off-screen size set
  mjData* data = nullptr;          // poses for the model pass
  mjrContext con;                  // MuJoCo's GL resources
  mjvScene scn;                    // abstract scene
  mjvOption vopt;                  // what is visualised
  bool has_scene = false;          // draw_model and a model given
  int font_scale = 0;              // the fonts con holds (font_scale_for)
  std::vector<std::uint8_t> rgba;  // read-back buffer, reused between frames

  ~Impl() {
    gl.make_current();
    mjr_freeContext(&con);
    if (has_scene) mjv_freeScene(&scn);
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
  }
};

TopDownRenderer::TopDownRenderer(const mjModel* model, const RenderOptions& opts)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.opts = opts;
  const GlContextInfo& info = s.gl.info();
  validate_image_size(
      opts.size, std::min({info.max_renderbuffer, info.max_viewport[0], info.max_viewport[1]}));
  if (opts.samples != 0 && opts.samples != 2 && opts.samples != 4 && opts.samples != 8) {
    throw std::invalid_argument("render: samples must be 0, 2, 4 or 8 (got " +
                                std::to_string(opts.samples) + ")");
  }
  if (!(opts.camera_height > 1.0)) {
    throw std::invalid_argument("render: camera_height must be above 1 m");
  }
  s.model = model ? mj_copyModel(nullptr, model) : empty_model();
  // The off-screen buffer is exactly the picture.
  s.model->vis.global.offwidth = opts.size.width;
  s.model->vis.global.offheight = opts.size.height;
  s.model->vis.quality.offsamples = opts.samples;
  if (!opts.effects) s.model->vis.quality.shadowsize = 64;  // no shadow map from above
  s.data = mj_makeData(s.model);

  mjr_defaultContext(&s.con);
  s.font_scale = font_scale_for(opts.size);
  mjr_makeContext(s.model, &s.con, s.font_scale);
  if (!s.con.glInitialized || s.con.offFBO == 0) {
    throw std::runtime_error("render: MuJoCo could not set up its off-screen buffer on OSMesa");
  }
  if (s.con.offWidth != opts.size.width || s.con.offHeight != opts.size.height) {
    throw std::runtime_error("render: MuJoCo made a " + std::to_string(s.con.offWidth) + "x" +
                             std::to_string(s.con.offHeight) + " off-screen buffer, not the " +
                             std::to_string(opts.size.width) + "x" +
                             std::to_string(opts.size.height) + " asked for");
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &s.con);
  s.has_scene = model != nullptr && opts.draw_model;
  if (s.has_scene) {
    mjv_defaultScene(&s.scn);
    mjv_makeScene(s.model, &s.scn, std::max(1000, 2 * s.model->ngeom + 100));
  }
  mjv_defaultOption(&s.vopt);
}

TopDownRenderer::~TopDownRenderer() = default;

const RenderOptions& TopDownRenderer::options() const {
  return impl_->opts;
}

void TopDownRenderer::use_fonts_for(const PathScene& scene) const {
  Impl& s = *impl_;
  const int scale = font_scale_for(s.opts.size, scene);
  if (scale == s.font_scale) return;
  s.gl.make_current();
  mjr_changeFont(scale, &s.con);
  s.font_scale = scale;
}

ViewLayout TopDownRenderer::layout_for(const PathScene& scene) const {
  validate_scene(scene);
  use_fonts_for(scene);
  return overlay_layout(scene, MjText(&impl_->con, impl_->opts.size), impl_->opts);
}

RenderedFrame TopDownRenderer::render(const PathScene& scene, const mjData* data, double until) {
  Impl& s = *impl_;
  validate_scene(scene);
  use_fonts_for(scene);
  s.gl.make_current();
  mjr_setBuffer(mjFB_OFFSCREEN, &s.con);
  const ImageSize size = s.opts.size;
  const MjText text(&s.con, size);
  RenderedFrame out;
  out.layout = overlay_layout(scene, text, s.opts);
  const ViewMapping& v = out.layout.view;
  const mjrRect viewport{0, 0, size.width, size.height};

  if (s.has_scene) {
    // Poses: the caller's qpos (or the model's rest pose), tracked bodies moved to `until`.
    mjModel* m = s.model;
    if (data) {
      mju_copy(s.data->qpos, data->qpos, m->nq);
      mju_copy(s.data->mocap_pos, data->mocap_pos, 3 * m->nmocap);
      mju_copy(s.data->mocap_quat, data->mocap_quat, 4 * m->nmocap);
    } else {
      mju_copy(s.data->qpos, m->qpos0, m->nq);
    }
    for (const RobotTrack& r : scene.robots) {
      if (r.body.empty()) continue;
      const std::vector<PoseSample> shown = track_until(r, until);
      if (!shown.empty()) place_body(m, s.data, r.body, shown.back());
    }
    mj_kinematics(m, s.data);
    mj_camlight(m, s.data);

    // The same view as a free camera, so the headlight shines straight down too.
    mjvCamera cam;
    mjv_defaultCamera(&cam);
    cam.type = mjCAMERA_FREE;
    cam.lookat[0] = v.pixel_to_world_x(size.width / 2.0);
    cam.lookat[1] = v.pixel_to_world_y(size.height / 2.0);
    cam.lookat[2] = scene.grid.surface_z;
    cam.distance = s.opts.camera_height;
    cam.azimuth = 90.0;
    cam.elevation = -90.0;
    mjv_updateScene(m, s.data, &s.vopt, nullptr, &cam, mjCAT_ALL, &s.scn);
    if (!s.opts.effects) {
      for (int f : {mjRND_SHADOW, mjRND_REFLECTION, mjRND_SKYBOX, mjRND_FOG, mjRND_HAZE}) {
        s.scn.flags[f] = 0;
      }
    }
    // Straight down from high above the picture's centre, North up. A plane parallel to the
    // image maps to pixels by a uniform scale, so the floor matches the overlay's mapping.
    const double D = s.opts.camera_height;
    const double half_h = size.height / 2.0 / v.pixels_per_metre;  // metres at the floor
    mjvGLCamera gc;
    gc.pos[0] = static_cast<float>(v.pixel_to_world_x(size.width / 2.0));
    gc.pos[1] = static_cast<float>(v.pixel_to_world_y(size.height / 2.0));
    gc.pos[2] = static_cast<float>(scene.grid.surface_z + D);
    gc.forward[0] = 0.0f, gc.forward[1] = 0.0f, gc.forward[2] = -1.0f;
    gc.up[0] = 0.0f, gc.up[1] = 1.0f, gc.up[2] = 0.0f;
    gc.frustum_near = static_cast<float>(std::max(0.5, D - 10.0));
    gc.frustum_far = static_cast<float>(D + 10.0);
    gc.frustum_top = static_cast<float>(gc.frustum_near * half_h / D);
    gc.frustum_bottom = -gc.frustum_top;
    gc.frustum_center = 0.0f;
    s.scn.camera[0] = gc;
    s.scn.camera[1] = gc;
    mjr_render(viewport, &s.scn, &s.con);
  } else {
    glDisable(GL_SCISSOR_TEST);
    glDepthMask(GL_TRUE);
    glClearDepth(1.0);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);  // as MuJoCo clears: alpha 0 marks "nothing here"
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  const OverlayPainter paint(size);
  OverlayPlaces places = draw_overlays(scene, until, out.layout, s.opts, paint, text);
  out.legend_swatches = std::move(places.legend_swatches);
  out.targets = std::move(places.targets);
  out.robot_colours = std::move(places.robot_colours);
  out.full_labels = places.full_labels;
  out.image = read_back(s.con, size, s.opts.page, s.rgba);
  return out;
}

}  // namespace garcia::render

#include "physics/obstacle_probe.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace garcia {

namespace {

// Could geoms a and b collide by their contype/conaffinity bits (MuJoCo's rule)?
bool may_collide(const mjModel* m, int a, int b) {
  return (m->geom_contype[a] & m->geom_conaffinity[b]) != 0 ||
         (m->geom_contype[b] & m->geom_conaffinity[a]) != 0;
}

// Conservative x-y bounds of a static geom posed in `d` (after mj_kinematics): exact for boxes,
// the bounding sphere for the other bounded types, everything for planes and height fields.
Box2 geom_bounds(const mjModel* m, const mjData* d, int g) {
  const mjtNum* p = d->geom_xpos + 3 * g;
  const mjtNum* r = d->geom_xmat + 9 * g;  // row-major rotation
  double hx = m->geom_rbound[g], hy = m->geom_rbound[g];
  if (m->geom_type[g] == mjGEOM_BOX) {
    const mjtNum* s = m->geom_size + 3 * g;
    hx = std::abs(r[0]) * s[0] + std::abs(r[1]) * s[1] + std::abs(r[2]) * s[2];
    hy = std::abs(r[3]) * s[0] + std::abs(r[4]) * s[1] + std::abs(r[5]) * s[2];
  } else if (m->geom_type[g] == mjGEOM_PLANE || m->geom_type[g] == mjGEOM_HFIELD || hx <= 0) {
    constexpr double kHuge = 1e9;
    return {-kHuge, -kHuge, kHuge, kHuge};
  }
  return {p[0] - hx, p[1] - hy, p[0] + hx, p[1] + hy};
}

}  // namespace

ObstacleProbe::ObstacleProbe(const Scene& scene, int robot) : m_(scene.model.get()) {
  if (m_ == nullptr || robot < 0 || robot >= static_cast<int>(scene.robots.size())) {
    throw std::invalid_argument("obstacle probe: the scene has no robot " + std::to_string(robot));
  }
  robot_ = scene.robots[static_cast<std::size_t>(robot)];
  d_.reset(mj_makeData(m_));
  mj_kinematics(m_, d_.get());  // static geoms at their places, for the bounds
  for (int g = 0; g < m_->ngeom; ++g) {
    const bool welded = m_->body_weldid[m_->geom_bodyid[g]] == 0;  // static: part of the world
    const bool ground = (m_->geom_conaffinity[g] & 2) != 0;
    if (welded && ground) grounds_.push_back(g);
    if (welded && !ground && may_collide(m_, g, robot_.chassis_geom)) {
      obstacles_.push_back(g);
      bounds_.push_back(geom_bounds(m_, d_.get(), g));
    }
  }
  // The chassis geom's offset from the body origin plus its bounding radius.
  const int c = robot_.chassis_geom;
  const mjtNum* off = m_->geom_pos + 3 * c;
  reach_ = std::hypot(off[0], off[1]) + m_->geom_rbound[c];
}

std::vector<int> ObstacleProbe::overlapping(const Pose2& pose) {
  return within(pose, 0.0);
}

std::vector<int> ObstacleProbe::within(const Pose2& pose, double margin_m) {
  const double r = reach_ + margin_m;
  const Box2 around{pose.x - r, pose.y - r, pose.x + r, pose.y + r};
  std::vector<int> out;
  bool posed = false;
  const int chassis = robot_.chassis_geom;
  mjContact contacts[mjMAXCONPAIR];
  for (std::size_t k = 0; k < obstacles_.size(); ++k) {
    if (!bounds_[k].intersects(around)) continue;  // too far for any heading
    if (!posed) {
      mjtNum* q = d_->qpos + robot_.qpos_adr;  // x y z qw qx qy qz; z stays at its start height
      q[0] = pose.x;
      q[1] = pose.y;
      q[3] = std::cos(pose.yaw / 2);
      q[4] = 0;
      q[5] = 0;
      q[6] = std::sin(pose.yaw / 2);
      mj_kinematics(m_, d_.get());
      posed = true;
    }
    const int g = obstacles_[k];
    // MuJoCo's table is filled for type1 <= type2; the pair is given in that order.
    int g1 = chassis, g2 = g;
    if (m_->geom_type[g1] > m_->geom_type[g2]) std::swap(g1, g2);
    const mjfCollision collide = mjCOLLISIONFUNC[m_->geom_type[g1]][m_->geom_type[g2]];
    if (collide == nullptr) continue;  // a pair MuJoCo itself never collides
    const int n = collide(m_, d_.get(), contacts, g1, g2, margin_m);
    for (int i = 0; i < n; ++i) {
      if (contacts[i].dist < margin_m) {
        out.push_back(g);
        break;
      }
    }
  }
  return out;
}

bool ObstacleProbe::ground_below(double x, double y, double z, double below_m) const {
  const mjtNum pnt[3] = {x, y, z};
  const mjtNum down[3] = {0, 0, -1};
  for (const int g : grounds_) {
    mjtNum dist = -1;
    if (m_->geom_type[g] == mjGEOM_MESH) {
      dist = mj_rayMesh(m_, d_.get(), g, pnt, down);
    } else if (m_->geom_type[g] == mjGEOM_HFIELD) {
      dist = mj_rayHfield(m_, d_.get(), g, pnt, down);
    } else {
      dist = mju_rayGeom(d_->geom_xpos + 3 * g, d_->geom_xmat + 9 * g, m_->geom_size + 3 * g, pnt,
                         down, m_->geom_type[g]);
    }
    if (dist >= 0 && dist <= below_m) return true;
  }
  return false;
}

std::string ObstacleProbe::label(int geom) const {
  const char* name = mj_id2name(m_, mjOBJ_GEOM, geom);
  if (name != nullptr && *name != '\0') return name;
  const int body = m_->geom_bodyid[geom];
  const char* body_name = mj_id2name(m_, mjOBJ_BODY, body);
  return "geom #" + std::to_string(geom) + " of body " +
         (body_name != nullptr && *body_name != '\0' ? std::string(body_name)
                                                     : "#" + std::to_string(body));
}

}  // namespace garcia

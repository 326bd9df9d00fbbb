#include "physics/obstacle_probe.h"

#include <cmath>
#include <stdexcept>

namespace garcia {

namespace {

// Could geoms a and b collide by their contype/conaffinity bits (MuJoCo's rule)?
bool may_collide(const mjModel* m, int a, int b) {
  return (m->geom_contype[a] & m->geom_conaffinity[b]) != 0 ||
         (m->geom_contype[b] & m->geom_conaffinity[a]) != 0;
}

}  // namespace

ObstacleProbe::ObstacleProbe(const Scene& scene, int robot) : m_(scene.model.get()) {
  if (m_ == nullptr || robot < 0 || robot >= static_cast<int>(scene.robots.size())) {
    throw std::invalid_argument("obstacle probe: the scene has no robot " + std::to_string(robot));
  }
  robot_ = scene.robots[static_cast<std::size_t>(robot)];
  d_.reset(mj_makeData(m_));
  for (int g = 0; g < m_->ngeom; ++g) {
    const bool welded = m_->body_weldid[m_->geom_bodyid[g]] == 0;  // static: part of the world
    const bool ground = (m_->geom_conaffinity[g] & 2) != 0;
    if (welded && !ground && may_collide(m_, g, robot_.chassis_geom)) obstacles_.push_back(g);
  }
}

std::vector<int> ObstacleProbe::overlapping(const Pose2& pose) {
  mjtNum* q = d_->qpos + robot_.qpos_adr;  // x y z qw qx qy qz; z stays at its start height
  q[0] = pose.x;
  q[1] = pose.y;
  q[3] = std::cos(pose.yaw / 2);
  q[4] = 0;
  q[5] = 0;
  q[6] = std::sin(pose.yaw / 2);
  mj_kinematics(m_, d_.get());
  std::vector<int> out;
  const int chassis = robot_.chassis_geom;
  mjContact contacts[mjMAXCONPAIR];
  for (const int g : obstacles_) {
    // MuJoCo's table is filled for type1 <= type2; the pair is given in that order.
    int g1 = chassis, g2 = g;
    if (m_->geom_type[g1] > m_->geom_type[g2]) std::swap(g1, g2);
    const mjfCollision collide = mjCOLLISIONFUNC[m_->geom_type[g1]][m_->geom_type[g2]];
    if (collide == nullptr) continue;  // a pair MuJoCo itself never collides
    const int n = collide(m_, d_.get(), contacts, g1, g2, 0);
    for (int c = 0; c < n; ++c) {
      if (contacts[c].dist < 0) {
        out.push_back(g);
        break;
      }
    }
  }
  return out;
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

// The MuJoCo scene of a scenario: its arena and one Garcia per robot at its start cell and
// heading. One place for it, used by the episode's World and by the renderer.
#pragma once

#include <string>

#include "episode/scenario.h"
#include "physics/scene_builder.h"

namespace garcia::episode {

// Robot i is named "r<i>". `models_dir` holds garcia.xml and arenas/.
SceneSpec scene_spec_of(const Scenario& s, const std::string& models_dir);

}  // namespace garcia::episode

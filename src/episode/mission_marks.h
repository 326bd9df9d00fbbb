// A mission's verdicts on the pictures (docs/missions.md, "Pictures"): each target's appear,
// served and cancel times and who served it, each robot's failures, as the render layer's plain
// data on a PathScene; and the part of result.json's `mission` section they come from, read
// back for `arena render`.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "episode/result.h"
#include "episode/scenario.h"
#include "render/path_scene.h"

namespace garcia::episode {

// Puts the verdicts of `m` (the run of `s`) on `scene` (made by make_path_scene from `s`):
// targets get their appear_s, served_s/served_by and the cancel events' times, robots their
// fail/recover spans (the first failure at the mission's failed_s, the rest at the events'
// times). Leaves the scene alone when the verdicts do not describe its targets: a one-shot run
// under an external host (its TAR replaced the targets the tracker judged) or a count that
// differs.
void apply_mission_marks(render::PathScene* scene, const Scenario& s, const MissionOut& m);

// The served and failure fields of result.json's `mission` section (nullopt: no such section,
// a result written before missions). Throws std::invalid_argument naming the field
// ("mission.targets[2].served_by") when one is malformed.
std::optional<MissionOut> read_mission_marks(const nlohmann::json& result);

}  // namespace garcia::episode

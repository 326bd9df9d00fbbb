#include "view/mcap_scene.h"

#include <cmath>
#include <stdexcept>

namespace garcia::view {

using nlohmann::json;

namespace {

json object_schema(const std::string& title, json properties) {
  return {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
          {"title", title},
          {"type", "object"},
          {"properties", std::move(properties)}};
}

json num() { return {{"type", "number"}}; }
json integer() { return {{"type", "integer"}}; }
json text() { return {{"type", "string"}}; }
json time_schema() { return {{"type", "object"}, {"properties", {{"sec", integer()}, {"nsec", integer()}}}}; }
json vec3() { return {{"type", "object"}, {"properties", {{"x", num()}, {"y", num()}, {"z", num()}}}}; }
json quat() {
  return {{"type", "object"}, {"properties", {{"x", num()}, {"y", num()}, {"z", num()}, {"w", num()}}}};
}
json pose_schema() { return {{"type", "object"}, {"properties", {{"position", vec3()}, {"orientation", quat()}}}}; }
json color() {
  return {{"type", "object"}, {"properties", {{"r", num()}, {"g", num()}, {"b", num()}, {"a", num()}}}};
}
json array_of(json items) { return {{"type", "array"}, {"items", std::move(items)}}; }

json scene_update_schema() {
  const json cube = {{"type", "object"},
                     {"properties", {{"pose", pose_schema()}, {"size", vec3()}, {"color", color()}}}};
  const json cylinder = {{"type", "object"},
                         {"properties",
                          {{"pose", pose_schema()}, {"size", vec3()}, {"bottom_scale", num()},
                           {"top_scale", num()}, {"color", color()}}}};
  const json line = {{"type", "object"},
                     {"properties",
                      {{"type", integer()}, {"pose", pose_schema()}, {"thickness", num()},
                       {"scale_invariant", {{"type", "boolean"}}}, {"points", array_of(vec3())},
                       {"color", color()}, {"colors", array_of(color())},
                       {"indices", array_of(integer())}}}};
  const json textp = {{"type", "object"},
                      {"properties",
                       {{"pose", pose_schema()}, {"billboard", {{"type", "boolean"}}},
                        {"font_size", num()}, {"scale_invariant", {{"type", "boolean"}}},
                        {"color", color()}, {"text", text()}}}};
  const json entity = {
      {"type", "object"},
      {"properties",
       {{"timestamp", time_schema()}, {"frame_id", text()}, {"id", text()},
        {"lifetime", time_schema()}, {"frame_locked", {{"type", "boolean"}}},
        {"metadata", array_of({{"type", "object"}, {"properties", {{"key", text()}, {"value", text()}}}})},
        {"arrows", array_of({{"type", "object"}})}, {"cubes", array_of(cube)},
        {"spheres", array_of({{"type", "object"}})}, {"cylinders", array_of(cylinder)},
        {"lines", array_of(line)}, {"triangles", array_of({{"type", "object"}})},
        {"texts", array_of(textp)}, {"models", array_of({{"type", "object"}})}}}};
  const json deletion = {{"type", "object"},
                         {"properties", {{"timestamp", time_schema()}, {"type", integer()}, {"id", text()}}}};
  return object_schema("foxglove.SceneUpdate",
                       {{"deletions", array_of(deletion)}, {"entities", array_of(entity)}});
}

json rgba(double r, double g, double b, double a) { return {{"r", r}, {"g", g}, {"b", b}, {"a", a}}; }

json pose_at(double x, double y, double z, double yaw) {
  return {{"position", {{"x", x}, {"y", y}, {"z", z}}},
          {"orientation", {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(yaw / 2)}, {"w", std::cos(yaw / 2)}}}};
}

json entity(double t, const std::string& id) {
  return {{"timestamp", foxglove_time(t)}, {"frame_id", "world"}, {"id", id},
          {"lifetime", foxglove_time(0)},  {"frame_locked", false}, {"metadata", json::array()},
          {"arrows", json::array()},       {"cubes", json::array()}, {"spheres", json::array()},
          {"cylinders", json::array()},    {"lines", json::array()}, {"triangles", json::array()},
          {"texts", json::array()},        {"models", json::array()}};
}

}  // namespace

std::string mcap_schema(const std::string& name) {
  json s;
  if (name == "foxglove.PoseInFrame") {
    s = object_schema(name, {{"timestamp", time_schema()}, {"frame_id", text()}, {"pose", pose_schema()}});
  } else if (name == "foxglove.SceneUpdate") {
    s = scene_update_schema();
  } else if (name == "foxglove.Log") {
    s = object_schema(name, {{"timestamp", time_schema()}, {"level", integer()}, {"message", text()},
                             {"name", text()}, {"file", text()}, {"line", integer()}});
  } else if (name == "garcia.ProtocolMessage") {
    s = object_schema(name, {{"sim_s", num()}, {"wall_s", num()}, {"at", text()}, {"src", text()},
                             {"dst", text()}, {"transport", text()}, {"bytes", integer()},
                             {"type", text()}, {"verdict", text()}, {"reason", text()}});
  } else if (name == "garcia.MissionEvent") {
    s = object_schema(name, {{"t", num()}, {"kind", text()}, {"robot", integer()},
                             {"target", integer()}, {"detail", text()}});
  } else {
    throw std::logic_error("no MCAP schema named " + name);
  }
  return s.dump();
}

json foxglove_time(double t) {
  const double whole = std::floor(t);
  long long nsec = std::llround((t - whole) * 1e9);
  long long sec = static_cast<long long>(whole);
  if (nsec >= 1000000000LL) {
    nsec -= 1000000000LL;
    ++sec;
  }
  return {{"sec", sec}, {"nsec", nsec}};
}

json pose_in_frame(double t, double x, double y, double yaw) {
  return {{"timestamp", foxglove_time(t)}, {"frame_id", "world"}, {"pose", pose_at(x, y, 0.0, yaw)}};
}

json arena_entity(const ArenaGeometry& a) {
  json e = entity(0, "arena");
  for (const FloorShape& s : a.shapes) {
    const json c = rgba(s.rgba[0], s.rgba[1], s.rgba[2], s.rgba[3]);
    if (s.shape == "box") {
      e["cubes"].push_back({{"pose", pose_at(s.x, s.y, s.z, s.yaw)},
                            {"size", {{"x", 2 * s.hx}, {"y", 2 * s.hy}, {"z", 2 * s.hz}}},
                            {"color", c}});
    } else {
      e["cylinders"].push_back({{"pose", pose_at(s.x, s.y, s.z, 0)},
                                {"size", {{"x", 2 * s.r}, {"y", 2 * s.r}, {"z", 2 * s.hz}}},
                                {"bottom_scale", 1.0}, {"top_scale", 1.0}, {"color", c}});
    }
  }
  const maps::GridSpec& g = a.grid;
  json points = json::array();
  auto point = [&](double x, double y) { points.push_back({{"x", x}, {"y", y}, {"z", g.surface_z + 0.002}}); };
  for (int r = 0; r <= g.rows; ++r) {
    point(g.origin_x, g.origin_y - r * g.square);
    point(g.origin_x + g.width(), g.origin_y - r * g.square);
  }
  for (int c = 0; c <= g.cols; ++c) {
    point(g.origin_x + c * g.square, g.origin_y);
    point(g.origin_x + c * g.square, g.origin_y - g.height());
  }
  e["lines"].push_back({{"type", 2},  // LINE_LIST: each pair of points is one segment
                        {"pose", pose_at(0, 0, 0, 0)}, {"thickness", 0.01},
                        {"scale_invariant", false}, {"points", points},
                        {"color", rgba(0.15, 0.15, 0.15, 1)}, {"colors", json::array()},
                        {"indices", json::array()}});
  for (const Cell& c : a.blocked) {
    e["cubes"].push_back({{"pose", pose_at(g.cell_center_x(c.col), g.cell_center_y(c.row), g.surface_z + 0.001, 0)},
                          {"size", {{"x", g.square}, {"y", g.square}, {"z", 0.002}}},
                          {"color", rgba(0.7, 0.35, 0.25, 0.35)}});
  }
  return e;
}

json targets_entity(double t, const ArenaGeometry& a, const EpisodeFiles& f,
                    const std::vector<std::string>& states) {
  json e = entity(t, "targets");
  const maps::GridSpec& g = a.grid;
  for (std::size_t j = 0; j < f.scenario.targets.size(); ++j) {
    const Cell c = f.scenario.targets[j];
    const std::string& st = j < states.size() ? states[j] : "open";
    json col = st == "served"      ? rgba(0.18, 0.55, 0.34, 0.9)
               : st == "assigned"  ? rgba(0.18, 0.44, 0.82, 0.9)
               : st == "cancelled" ? rgba(0.3, 0.3, 0.3, 0.9)
               : st == "hidden"    ? rgba(0.6, 0.6, 0.6, 0.35)
                                   : rgba(0.88, 0.54, 0.0, 0.9);
    const double x = g.cell_center_x(c.col), y = g.cell_center_y(c.row);
    e["cylinders"].push_back({{"pose", pose_at(x, y, g.surface_z + 0.01, 0)},
                              {"size", {{"x", 0.6 * g.square}, {"y", 0.6 * g.square}, {"z", 0.02}}},
                              {"bottom_scale", 1.0}, {"top_scale", 1.0}, {"color", col}});
    e["texts"].push_back({{"pose", pose_at(x, y, g.surface_z + 0.1, 0)}, {"billboard", true},
                          {"font_size", 14.0}, {"scale_invariant", true},
                          {"color", rgba(0.1, 0.1, 0.1, 1)},
                          {"text", "t" + std::to_string(j) + " " + st}});
  }
  return e;
}

json protocol_message(const TapLine& m) {
  json j = {{"sim_s", m.sim_s}, {"wall_s", m.wall_s}, {"at", m.at},       {"src", m.src},
            {"dst", m.dst},     {"transport", m.transport}, {"bytes", m.bytes}, {"type", m.type},
            {"verdict", m.verdict}};
  if (!m.reason.empty()) j["reason"] = m.reason;
  return j;
}

}  // namespace garcia::view

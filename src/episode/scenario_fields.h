// Every field of a scenario, declared once. Each struct of scenario.h has one `fields(s, v)`
// here (in the manner of Drake's Serialize(Archive*)): it calls the visitor `v` once per field,
// in the order a file is read, with the JSON name, the member, a help line and a Field. That one
// declaration drives parse_scenario and to_json (scenario_json.cc), the unknown-field check (a
// field not visited is unknown), the `arena run` options' --help (field_catalog.h) and the test
// that schemas/scenario.schema.json lists exactly these fields. S is T or const T (a writer).
//   v(name, member, help, field)               a value: string, int, uint64, double, bool,
//                                              an enum (EnumNames below) or a JSON object
//   v.object(name, block, help, field)         a nested block, visited by its own fields(); a
//                                              std::optional block is present when given
//   v.list(name, vector, help, field)          an array of blocks
//   v.targets(name, cells, timing, help, field)  "targets": cells and their timing, which the
//                                              Scenario keeps in two vectors (TargetEntry)
// Help lines may name the registries as {allocators}, {planners} and {arenas}: a help text
// expands them from the registries (field_catalog.h), so no list is typed by hand.
#pragma once

#include <array>
#include <concepts>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

#include "episode/scenario.h"

namespace garcia::episode {

// How one field travels; by default optional, read and written.
struct Field {
  bool required = false;  // a file without it is refused ("missing field")
  bool write = true;      // to_json writes it (false: at its default, the output leaves it out)
  bool present = true;    // the field exists here at all (false: an event's field of another
                          // kind; given anyway, it is refused as unknown)
  bool heading = false;   // a compass heading: upper-cased, one of N NE E SE S SW W NW
  bool or_name = false;   // a block that may also be given as a plain string (its first field)
};

template <class S, class T>
concept Is = std::same_as<std::remove_const_t<S>, T>;  // S is T or const T

// The names of an enum's values as files and options spell them, and the noun of messages.
template <class E>
struct EnumNames;
template <>
struct EnumNames<ClockMode> {
  static constexpr const char* kNoun = "clock mode";
  static constexpr std::array<std::pair<ClockMode, const char*>, 2> kValues{
      {{ClockMode::kLockstep, "lockstep"}, {ClockMode::kRealtime, "realtime"}}};
};
template <>
struct EnumNames<HostKind> {
  static constexpr const char* kNoun = "host";
  static constexpr std::array<std::pair<HostKind, const char*>, 2> kValues{
      {{HostKind::kBuiltIn, "built-in"}, {HostKind::kExternal, "external"}}};
};
template <>
struct EnumNames<Replan> {
  static constexpr const char* kNoun = "policy";
  static constexpr std::array<std::pair<Replan, const char*>, 4> kValues{
      {{Replan::kNone, "none"},
       {Replan::kOnIdle, "on-idle"},
       {Replan::kAutonomous, "autonomous"},
       {Replan::kOnChange, "on-change"}}};
};
template <>
struct EnumNames<EventKind> {
  static constexpr const char* kNoun = "event";
  static constexpr std::array<std::pair<EventKind, const char*>, 5> kValues{
      {{EventKind::kFail, "fail"},
       {EventKind::kRecover, "recover"},
       {EventKind::kStall, "stall"},
       {EventKind::kCancel, "cancel"},
       {EventKind::kLoss, "loss"}}};
};
template <class E>
concept NamedEnum = requires { EnumNames<E>::kValues; };

// A block that may be absent (std::optional<T>): read when given, written when set.
template <class T>
struct OptionalOf : std::false_type {};
template <class T>
struct OptionalOf<std::optional<T>> : std::true_type {};
template <class T>
concept OptionalBlock = OptionalOf<std::remove_const_t<T>>::value;

template <NamedEnum E>
const char* enum_name(E e) {  // its name; the first one for a value not in the table
  for (const auto& [value, name] : EnumNames<E>::kValues) {
    if (value == e) return name;
  }
  return EnumNames<E>::kValues[0].second;
}
template <NamedEnum E>
std::optional<E> enum_from_name(const std::string& name) {  // nullopt: no value has that name
  for (const auto& [value, n] : EnumNames<E>::kValues) {
    if (name == n) return value;
  }
  return std::nullopt;
}
// "a, b or c" (sep ", ", last " or "), for messages and help.
template <NamedEnum E>
std::string enum_choices(const char* sep, const char* last) {
  std::string out;
  const auto& values = EnumNames<E>::kValues;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += i + 1 == values.size() ? last : sep;
    out += values[i].second;
  }
  return out;
}

// One entry of "targets" as a file writes it: the cell and its timing (Scenario::targets and
// Scenario::timing, which is empty for a static target set).
struct TargetEntry {
  Cell cell;
  TargetTiming timing;
};

// Event kinds that name a robot, a duration and a probability (the rest: a target, cancel).
constexpr bool uses_robot(EventKind k) {
  return k == EventKind::kFail || k == EventKind::kRecover || k == EventKind::kStall;
}
constexpr bool uses_duration(EventKind k) {
  return k == EventKind::kStall || k == EventKind::kLoss;
}

template <Is<RobotSpec> S, class V>
void fields(S& r, V& v) {
  v("row", r.cell.row, "Start row (0..99, inside the arena's grid; grows South)", {.required = true});
  v("col", r.cell.col, "Start column (0..99, inside the arena's grid; grows East)",
    {.required = true});
  v("facing", r.facing, "Start heading: N NE E SE S SW W NW (the thesis's robots face North)",
    {.heading = true});
}

template <Is<Cell> S, class V>
void fields(S& c, V& v) {
  v("row", c.row, "Row of the cell (inside the arena's grid)", {.required = true});
  v("col", c.col, "Column of the cell (inside the arena's grid)", {.required = true});
}

template <Is<TargetEntry> S, class V>
void fields(S& t, V& v) {
  v("row", t.cell.row, "Target row (0..99, inside the arena's grid)", {.required = true});
  v("col", t.cell.col, "Target column (0..99, inside the arena's grid)", {.required = true});
  v("appear_s", t.timing.appear_s,
    "Simulated time at which it becomes known (> 0 needs mission.replan other than none)",
    {.write = t.timing.appear_s != 0});
  v("service_s", t.timing.service_s,
    "How long a robot must stay within mission.serve_radius_m of it for it to count as served",
    {.write = t.timing.service_s != 0});
}

template <Is<AllocatorSpec> S, class V>
void fields(S& a, V& v) {
  v("name", a.name, "Allocator: one of {allocators}", {.required = true});
  v("plugin", a.plugin,
    "Shared library exporting a user allocator (docs/allocators.md), relative to the scenario "
    "file; every robot of the run uses it; empty: a built-in");
  v("costs", a.costs,
    "What robots rank targets by: euclidean, the straight-line cell distance (the thesis), or "
    "path, the planner's path cost in metres of wheel travel");
  v("params", a.params, "Allocator-specific parameters, e.g. {\"beta\": 0.7}");
}

template <Is<ClockSpec> S, class V>
void fields(S& c, V& v) {
  v("mode", c.mode,
    "lockstep (as fast as the CPU, reproducible) or realtime (paced by rtf); an external host "
    "without a mode runs realtime");
  v("rtf", c.rtf, "Real-time factor of the realtime clock: simulated seconds per wall second");
}

template <Is<PhysicsSpec> S, class V>
void fields(S& p, V& v) {
  v("tiles", p.tiles,
    "How the physics steps: 1, one MuJoCo model; auto, tiles of about 80 robots when the team is "
    "larger than 200; or COLSxROWS. Tiles are separate models that hand robots over at their "
    "borders (docs/architecture.md, \"Tiles\")");
  v("threads", p.threads, "Threads stepping the tiles (1..64; results do not depend on it)");
}

template <Is<NetworkSpec> S, class V>
void fields(S& n, V& v) {
  v("udp_port", n.udp_port, "UDP port (UDP_PORT of the thesis)");
  v("tcp_port", n.tcp_port, "TCP port (TCP_PORT of the thesis)");
  v("host_address", n.host_address, "Address of the built-in host");
  v("robot_base", n.robot_base, "Address of robot 0; robot i gets base + i (last octet <= 254)");
  v("broadcast", n.broadcast, "Broadcast address reaching every robot (e.g. 10.77.0.255)");
  v("loss", n.loss, "Probability that a datagram or TCP message is dropped");
  v("host", n.host,
    "built-in: the run's own host sends MAP/LOC/TAR/BEGIN; external: no host, the robots beacon "
    "and wait for a program outside (docs/protocol.md); ends on QUIT or the time limit; realtime "
    "clock");
  v("bind", n.bind,
    "Robot addresses A-B (or A) on any interface instead of the loopback layout; robot i gets "
    "the i-th and robot_base defaults to A");
  v("allow_hosts", n.allow_hosts,
    "CONTROL (STOP, QUIT, ...) only from CIDR[,CIDR]; others are logged and ignored; empty: "
    "everyone");
  v("expected_robots", n.expected_robots,
    "External host: team size each robot waits for before deciding (0: whoever is known at "
    "BEGIN)");
  v("control_key_file", n.control_key_file,
    "Team key file (docs/security.md), relative to the scenario; empty: no key (thesis wire)",
    {.write = !n.control_key_file.empty()});
  v("control_auth", n.control_auth,
    "Control auth: off, sign (tags sent, untagged accepted and counted) or require (untagged, "
    "forged and replayed refused); empty: require with a key, off without",
    {.write = !n.control_auth.empty()});
}

// The radio's fields (docs/radio.md). A preset in `model` sets every other field; the fields
// given beside it override the preset's (radio_spec.h resolves that after reading).
template <Is<RadioSpec> S, class V>
void fields(S& r, V& v) {
  auto& c = r.config;
  v("model", r.model,
    "Radio between the simulated endpoints: perfect (everything delivered), disc (delivered "
    "within range_m, never beyond), log-distance (path loss, shadowing, packet error), or a "
    "preset: wifi (gz-sim RFComms' defaults), range-and-bearing (ARGoS foot-bot's: 3 m, walls)");
  v("range_m", c.range_m,
    "Radio range in metres: the disc's radius, log-distance's maximum (0: none)");
  v("host_range_m", c.host_range_m,
    "The built-in host's links reach this far (0: range_m), as a base station with a taller mast");
  v("drop_prob", c.drop_prob,
    "Probability an in-range message is lost anyway (ARGoS's packet_drop_prob), counted as faded");
  v("antenna_height_m", c.antenna_height_m, "Height of the radio's sight lines above the map");
  v("capacity_bps", c.capacity_bps,
    "Each node's transmit capacity in bits per 1 s window; beyond it messages are lost (0: "
    "unlimited)");
  v("tx_power_dbm", c.tx_power_dbm, "log-distance: transmit power (dBm)");
  v("l0_db", c.l0_db, "log-distance: path loss at d0_m (dB)");
  v("d0_m", c.d0_m, "log-distance: reference distance; closer links count as d0 (metres)");
  v("exponent", c.exponent, "log-distance: path-loss exponent n");
  v("sigma_db", c.sigma_db, "log-distance: shadowing standard deviation (dB)");
  v("noise_floor_dbm", c.noise_floor_dbm, "log-distance: receiver noise floor (dBm)");
  v("walls", c.walls, "A link whose straight line crosses a wall or obstacle is blocked");
  v("per_byte", c.per_byte,
    "log-distance: packet error counts the bit error rate per byte (as RFComms), else per bit");
  v.object("host_cell", r.host_cell,
           "The built-in host's radio at this cell's centre (default: the middle of the map's "
           "south edge)",
           {.write = r.host_cell.has_value()});
  v("vfc", r.vfc,
    "Robots relay beacons and preference vectors through virtual fusion centres (the lowest "
    "address of each radio neighbourhood), so a team out of one another's range still hears "
    "every robot",
    {.write = r.vfc});
}

template <Is<OutputSpec> S, class V>
void fields(S& o, V& v) {
  v("dir", o.dir, "Output directory (created)");
  v("trajectories", o.trajectories, "Write trajectories.csv");
  v("messages", o.messages, "Write messages.jsonl (the tap)");
  v("image", o.image, "Render paths.png");
  v("image_width", o.image_width, "paths.png width in pixels (160..8192)");
  v("image_height", o.image_height, "paths.png height in pixels (120..8192)");
  v("sample_period_s", o.sample_period_s, "Trajectory sampling period in simulated seconds");
}

template <Is<MissionSpec> S, class V>
void fields(S& m, V& v) {
  v("replan", m.replan,
    "Mission replan policy (docs/missions.md): none (one decision, the thesis), on-idle (the "
    "host sends the open targets and BEGIN again when the team is idle), autonomous (after the "
    "first round the robots start every round themselves; the host only sends TAR when targets "
    "appear), on-change (as on-idle, and a new or cancelled target or a failed or recovered "
    "robot makes the host STOP the team and decide again)");
  v("serve_radius_m", m.serve_radius_m,
    "A target is held within this of its centre (0: reach_radius_m)");
  v("silence_timeout_s", m.silence_timeout_s,
    "Simulated seconds a robot may go unheard before the others leave it out of a round");
}

template <Is<EventSpec> S, class V>
void fields(S& e, V& v) {
  v("at_s", e.at_s, "Simulated time it happens (events listed by at_s)", {.required = true});
  v("kind", e.kind, "What happens: fail, recover, stall, cancel or loss", {.required = true});
  v("robot", e.robot, "fail, recover, stall: the robot index",
    {.required = true, .present = uses_robot(e.kind)});
  v("target", e.target, "cancel: the target index",
    {.required = true, .present = e.kind == EventKind::kCancel});
  v("for_s", e.for_s, "stall, loss: how long (simulated seconds)",
    {.required = true, .present = uses_duration(e.kind)});
  v("p", e.p, "loss: drop probability of every datagram and message, on top of network.loss",
    {.required = true, .present = e.kind == EventKind::kLoss});
}

template <Is<Scenario> S, class V>
void fields(S& s, V& v) {
  v("name", s.name, "Free text, copied into result.json");
  v("arena", s.arena,
    "Arena: one of {arenas}, or open-RxC for a generated open field of R x C cells");
  v.list("robots", s.robots, "One entry per robot; robot i gets address network.robot_base + i",
         {.required = true});
  v.targets("targets", s.targets, s.timing, "Target cells; target j is t<j> on the wire",
            {.required = true});
  v.object("allocator", s.allocator, "Who decides: an allocator name, or {name, params, ...}",
           {.or_name = true});
  v("planner", s.planner,
    "How robots drive: one of {planners}; or auto: prioritized for 10 robots or more, else "
    "astar on an arena whose occupancy map blocks a cell, else thesis-grid");
  v("seed", s.seed, "Seed of every random draw of the run");
  v.object("clock", s.clock, "Lockstep or realtime");
  v.object("physics", s.physics, "One MuJoCo model or tiles (written when not the default)",
           {.write = s.physics.tiles != PhysicsSpec{}.tiles ||
                     s.physics.threads != PhysicsSpec{}.threads});
  v.object("network", s.network, "Ports, addresses, loss, who hosts");
  v.object("radio", s.radio, "Range, walls, capacity (written when not the perfect default)",
           {.write = s.radio.model != "perfect" || s.radio.config != net::RadioConfig{} ||
                     s.radio.host_cell.has_value() || s.radio.vfc});
  v("time_limit_s", s.time_limit_s, "Simulated seconds before the episode is cut off");
  v("reach_radius_m", s.reach_radius_m,
    "A robot reached its target when its ground-truth centre ends this close (metres) to the "
    "target cell's centre");
  v.object("outputs", s.outputs, "Files written");
  const MissionSpec d;
  v.object("mission", s.mission, "Tasks over time (written when not the default)",
           {.write = s.mission.replan != d.replan || s.mission.serve_radius_m != d.serve_radius_m ||
                     s.mission.silence_timeout_s != d.silence_timeout_s});
  v.list("events", s.events, "Failures, stalls, cancels and loss bursts, listed by at_s",
         {.write = !s.events.empty()});
}

}  // namespace garcia::episode

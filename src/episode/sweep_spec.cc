#include "episode/sweep_spec.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include "episode/arena_occupancy.h"
#include "episode/default_scenario.h"
#include "episode/json_fields.h"
#include "episode/mission_json.h"
#include "episode/overrides.h"
#include "episode/planner_choice.h"
#include "episode/records_json.h"
#include "episode/scenario_json.h"

namespace garcia::episode {

using nlohmann::json;

namespace {

constexpr const char* kWhat = "sweep spec";

template <typename T, typename Check>
std::vector<T> read_list(ObjectReader& r, const std::string& key, Check check) {
  std::vector<T> out;
  const auto items = r.array(key);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const json& v = *items[i];
    const std::string field = index_path(r.field(key), i);
    if constexpr (std::is_same_v<T, std::string>) {
      if (!v.is_string()) {
        throw std::invalid_argument(std::string(kWhat) + ": " + field + ": expected a string");
      }
    } else if constexpr (std::is_integral_v<T>) {
      if (!v.is_number_integer()) {
        throw std::invalid_argument(std::string(kWhat) + ": " + field + ": expected an integer");
      }
    } else {
      if (!v.is_number()) {
        throw std::invalid_argument(std::string(kWhat) + ": " + field + ": expected a number");
      }
    }
    const T x = v.get<T>();
    check(x, field);
    out.push_back(x);
  }
  if (r.has(key) && out.empty()) r.fail(key, "must not be empty (leave it out to keep the base)");
  return out;
}

[[noreturn]] void bad(const std::string& field, const std::string& message) {
  throw std::invalid_argument(std::string(kWhat) + ": " + field + ": " + message);
}

// A path of the spec: relative ones are relative to the spec's directory (`spec_dir`, itself
// as given: relative to the current directory, or absolute).
std::string spec_path(const std::string& spec_dir, const std::string& p) {
  const std::filesystem::path path(p);
  if (path.is_absolute()) return p;
  return (std::filesystem::path(spec_dir) / path).lexically_normal().string();
}

// The same as an absolute path, for what an episode process opens from its own directory.
std::string absolute_path(const std::string& spec_dir, const std::string& p) {
  return std::filesystem::absolute(spec_path(spec_dir, p)).lexically_normal().string();
}

std::string format_loss(double loss) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", loss);
  return buf;
}

// The axis values of one point of the product (0 robots/targets: keep the base's).
struct PointAxes {
  std::string allocator, replan, planner, arena;
  int robots = 0, targets = 0;
  std::uint64_t seed = 0;
  double loss = 0;
  double radio_range = 0;  // 0: the base's
};

// An allocators-axis entry: the allocator's name, and "+vfc" after it for radio.vfc on (the
// only option parse_sweep_spec lets through).
struct AllocatorEntry {
  std::string name;
  bool vfc = false;
};
AllocatorEntry parse_allocator_entry(const std::string& entry) {
  const std::size_t plus = entry.find('+');
  if (plus == std::string::npos) return {entry, false};
  return {entry.substr(0, plus), true};  // the spec's reader allowed only "+vfc"
}

// Point `k` of the sweep with its own ports and loopback block 127.<a>.<b>.x, the axis values
// applied as `arena run` applies its options.
SweepEpisode make_point(const SweepSpec& spec, const Catalog& catalog,
                        const std::map<std::string, std::string>& plugin_of, int k,
                        const PointAxes& p) {
  const Scenario& b = spec.base;
  SweepEpisode e;
  e.index = k;
  e.allocator = p.allocator;
  e.robots = p.robots > 0 ? p.robots : static_cast<int>(b.robots.size());
  e.targets = p.targets > 0 ? p.targets : static_cast<int>(b.targets.size());
  e.seed = p.seed;
  e.loss = p.loss;
  e.radio_range = p.radio_range;
  const AllocatorEntry entry = parse_allocator_entry(p.allocator);
  char id[64];
  std::snprintf(id, sizeof id, "%04d", k);
  std::string axes = "-" + p.allocator;
  if (!spec.replans.empty()) axes += "-" + p.replan;
  if (!spec.planners.empty()) axes += "-" + p.planner;
  if (!spec.arenas.empty()) axes += "-" + p.arena;
  e.id = std::string(id) + axes + "-r" + std::to_string(e.robots) + "-t" +
         std::to_string(e.targets) + "-s" + std::to_string(p.seed) + "-l" + format_loss(p.loss);
  if (!spec.radio_ranges.empty()) e.id += "-rr" + format_loss(p.radio_range);
  const int udp = spec.base_port + 2 * k;
  if (udp + 1 > 65535) {
    throw std::invalid_argument("sweep spec: base_port: " + std::to_string(k + 1) +
                                " episodes need ports up to " + std::to_string(udp + 1) +
                                " (> 65535); lower base_port or shrink the sweep");
  }
  Scenario point = b;
  point.name = b.name + " / " + e.id;
  const std::string block =
      "127." + std::to_string(1 + k / 256) + "." + std::to_string(k % 256) + ".";
  point.network.robot_base = block + "10";
  ScenarioOverrides o;
  if (entry.name != b.allocator.name) o.allocator = entry.name;
  if (const auto it = plugin_of.find(entry.name); it != plugin_of.end()) {
    o.allocator = entry.name;
    o.allocator_plugin = it->second;
  }
  if (entry.vfc) o.vfc = true;
  if (p.radio_range > 0) {
    o.radio_range = p.radio_range;
    if (b.radio.model == "perfect") o.radio = "disc";  // a range needs a model that has one
  }
  if (p.planner != b.planner) o.planner = p.planner;
  o.replan = p.replan;
  if (p.arena != b.arena) o.arena = p.arena;
  o.seed = p.seed;
  o.loss = p.loss;
  if (p.robots > 0) o.robots = p.robots;
  if (p.targets > 0) o.targets = p.targets;
  o.udp_port = udp;
  o.tcp_port = udp + 1;
  o.host_address = block + "2";
  o.out = (std::filesystem::path(spec.out) / e.id).string();
  try {
    e.scenario = apply_overrides(std::move(point), o, catalog);
  } catch (const std::invalid_argument& err) {
    throw std::invalid_argument(std::string(err.what()) + " (sweep point " + e.id + ")");
  }
  e.arena = e.scenario.arena;
  e.replan = to_string(e.scenario.mission.replan);
  // "auto" as the episode will resolve it, so rows and groups name the planner that runs.
  e.planner = e.scenario.planner;
  if (e.planner == kAutoPlanner && !catalog.models_dir.empty()) {
    e.planner = choose_planner(e.planner, *arena_occupancy(e.scenario.arena, catalog.models_dir),
                               static_cast<int>(e.scenario.robots.size()));
  }
  return e;
}

}  // namespace

SweepSpec parse_sweep_spec(const json& j, const std::string& spec_dir) {
  SweepSpec s;
  s.base = default_scenario();
  ObjectReader r(j, kWhat, "");
  if (r.has("base")) {
    const json& b = r.raw("base");
    // Each episode's scenario.json lives in its own directory, where a relative plugin path
    // would be looked up: the base's plugin is made absolute here.
    if (b.is_string()) {
      s.base = load_scenario_file(spec_path(spec_dir, b.get<std::string>()));
      // load_scenario_file made it relative to the current directory (from its file's).
      if (!s.base.allocator.plugin.empty()) {
        s.base.allocator.plugin = absolute_path(".", s.base.allocator.plugin);
      }
    } else if (b.is_object()) {
      s.base = parse_scenario(b);
      if (!s.base.allocator.plugin.empty()) {  // an inline base's paths are the spec's
        s.base.allocator.plugin = absolute_path(spec_dir, s.base.allocator.plugin);
      }
    } else {
      r.fail("base", "expected a scenario file name or an inline scenario object");
    }
  }
  s.allocators = read_list<std::string>(r, "allocators", [](const std::string& a, auto& f) {
    if (a.empty()) bad(f, "must not be empty");
    const std::size_t plus = a.find('+');
    if (plus != std::string::npos && a.substr(plus + 1) != "vfc") {
      bad(f, "'" + a + "': after '+' only vfc (relays through fusion centres) may follow");
    }
  });
  s.allocator_plugins =
      read_list<std::string>(r, "allocator_plugins", [](const std::string& a, auto& f) {
        if (a.empty()) bad(f, "must not be empty");
      });
  for (std::string& p : s.allocator_plugins) p = absolute_path(spec_dir, p);
  s.replans = read_list<std::string>(r, "replans", [](const std::string& a, auto& f) {
    if (!parse_replan(a)) bad(f, "'" + a + "' is not one of none, on-idle, autonomous, on-change");
  });
  s.planners = read_list<std::string>(r, "planners", [](const std::string& a, auto& f) {
    if (a.empty()) bad(f, "must not be empty");
  });
  s.arenas = read_list<std::string>(r, "arenas", [](const std::string& a, auto& f) {
    if (a.empty()) bad(f, "must not be empty");
  });
  s.robots = read_list<int>(r, "robots", [](int n, auto& f) {
    if (n < 1 || n > 200) bad(f, "a robot count is 1..200");
  });
  if (r.has("targets") && r.raw("targets").is_string()) {
    if (r.raw("targets").get<std::string>() != "robots") {
      r.fail("targets", "expected a list of counts or \"robots\" (as many targets as robots)");
    }
    s.targets_as_robots = true;
  } else {
    s.targets = read_list<int>(r, "targets", [](int n, auto& f) {
      if (n < 1 || n > 10000) bad(f, "a target count is 1..10000");
    });
  }
  if (r.has("seeds") && r.raw("seeds").is_object()) {
    ObjectReader sr = r.object("seeds");
    std::uint64_t from = 1;
    int count = 0;
    sr.get("from", &from);
    sr.get("count", &count, true);
    sr.reject_unknown();
    if (count < 1 || count > 100000) sr.fail("count", "must be 1..100000");
    for (int i = 0; i < count; ++i) s.seeds.push_back(from + static_cast<std::uint64_t>(i));
  } else {
    s.seeds = read_list<std::uint64_t>(r, "seeds", [](std::uint64_t, auto&) {});
  }
  s.loss = read_list<double>(r, "loss", [](double l, auto& f) {
    if (!(l >= 0 && l < 1)) bad(f, "a loss rate is a probability in [0, 1)");
  });
  s.radio_ranges = read_list<double>(r, "radio_ranges", [](double m, auto& f) {
    if (!(m > 0 && m < 1e6)) bad(f, "a radio range is a distance in metres, > 0");
  });

  r.get("out", &s.out);
  if (s.out.empty()) r.fail("out", "must not be empty");
  s.out = spec_path(spec_dir, s.out);  // like base: relative to the spec, given or default
  r.get("jobs", &s.jobs);
  if (s.jobs < 0 || s.jobs > 256) r.fail("jobs", "must be 0 (= cores) .. 256");
  r.get("base_port", &s.base_port);
  if (s.base_port < 1024 || s.base_port > 65000) r.fail("base_port", "must be 1024..65000");
  if (r.has("slurm")) s.slurm = parse_slurm_options(r.object("slurm"));
  r.reject_unknown();
  return s;
}

SweepSpec load_sweep_spec_file(const std::string& path) {
  const json j = read_json_file(path, "sweep spec");
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_sweep_spec(j, dir.empty() ? "." : dir);
}

std::vector<SweepEpisode> expand_sweep(const SweepSpec& spec, const Catalog& catalog) {
  const Scenario& b = spec.base;
  check_against(b, catalog);
  std::vector<std::string> allocators = spec.allocators.empty() && spec.allocator_plugins.empty()
                                            ? std::vector<std::string>{b.allocator.name}
                                            : spec.allocators;
  std::map<std::string, std::string> plugin_of;  // allocator name -> plugin path
  for (std::size_t i = 0; i < spec.allocator_plugins.size(); ++i) {
    const std::string& p = spec.allocator_plugins[i];
    const std::string name =
        plugin_allocator_name(p, "allocator_plugins[" + std::to_string(i) + "]");
    plugin_of[name] = p;
    if (std::find(allocators.begin(), allocators.end(), name) == allocators.end()) {
      allocators.push_back(name);
    }
  }
  const std::vector<std::string> replans =
      spec.replans.empty() ? std::vector<std::string>{to_string(b.mission.replan)} : spec.replans;
  const std::vector<std::string> planners =
      spec.planners.empty() ? std::vector<std::string>{b.planner} : spec.planners;
  const std::vector<std::string> arenas =
      spec.arenas.empty() ? std::vector<std::string>{b.arena} : spec.arenas;
  const std::vector<int> robots =
      spec.robots.empty() ? std::vector<int>{0} : spec.robots;  // 0 = keep the base's
  const std::vector<int> targets = spec.targets.empty() ? std::vector<int>{0} : spec.targets;
  const std::vector<std::uint64_t> seeds =
      spec.seeds.empty() ? std::vector<std::uint64_t>{b.seed} : spec.seeds;
  const std::vector<double> losses =
      spec.loss.empty() ? std::vector<double>{b.network.loss} : spec.loss;
  const std::vector<double> ranges =
      spec.radio_ranges.empty() ? std::vector<double>{0} : spec.radio_ranges;  // 0: the base's

  // The product, last axis fastest: an odometer over the axis sizes.
  const std::size_t sizes[] = {allocators.size(), replans.size(), planners.size(),
                               arenas.size(),     robots.size(),  targets.size(),
                               seeds.size(),      losses.size(), ranges.size()};
  std::size_t total = 1;
  for (std::size_t n : sizes) total *= n;
  std::vector<SweepEpisode> out;
  for (std::size_t k = 0; k < total; ++k) {
    std::size_t idx[9];
    std::size_t rest = k;
    for (int a = 8; a >= 0; --a) {
      idx[a] = rest % sizes[a];
      rest /= sizes[a];
    }
    PointAxes p{allocators[idx[0]], replans[idx[1]], planners[idx[2]], arenas[idx[3]],
                robots[idx[4]],     targets[idx[5]], seeds[idx[6]],    losses[idx[7]],
                ranges[idx[8]]};
    if (spec.targets_as_robots) {
      p.targets = p.robots > 0 ? p.robots : static_cast<int>(b.robots.size());
    }
    out.push_back(make_point(spec, catalog, plugin_of, static_cast<int>(k), p));
  }
  return out;
}

}  // namespace garcia::episode

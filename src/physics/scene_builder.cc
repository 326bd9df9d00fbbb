#include "physics/scene_builder.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/data_dir.h"
#include "physics/generated_arena.h"

namespace garcia {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

constexpr const char* kRangerSites[kNumRangers] = {"ir_front_left", "ir_front_right",
                                                   "ir_side_left",  "ir_side_right",
                                                   "ir_rear_left",  "ir_rear_right"};

// Attributes that name an object (so they get the robot's prefix).
bool is_reference_attribute(const char* attr) {
  static const std::set<std::string> kRefs = {
      "name",    "joint",  "joint1",   "joint2",    "body",       "body1",        "body2",
      "site",    "geom",   "geom1",    "geom2",     "tendon",     "tendon1",      "tendon2",
      "objname", "target", "actuator", "cranksite", "slidersite", "jointinparent"};
  return kRefs.count(attr) != 0;
}

// Prefix every reference attribute in the subtree rooted at e.
void prefix_names(XMLElement* e, const std::string& prefix) {
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
    if (is_reference_attribute(a->Name())) {
      e->SetAttribute(a->Name(), (prefix + a->Value()).c_str());
    }
  }
  for (XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    prefix_names(c, prefix);
  }
}

// The first child element of `parent` called `name`, created (as first or last child) if absent.
XMLElement* child(XMLDocument& doc, XMLElement* parent, const char* name, bool create_first) {
  XMLElement* e = parent->FirstChildElement(name);
  if (e != nullptr) return e;
  e = doc.NewElement(name);
  if (create_first) {
    parent->InsertFirstChild(e);
  } else {
    parent->InsertEndChild(e);
  }
  return e;
}

void load_xml(XMLDocument& doc, const std::string& path, const char* what) {
  if (!fs::exists(path)) {
    throw std::invalid_argument(std::string(what) + " file '" + path + "' does not exist");
  }
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error(std::string(what) + " file '" + path +
                             "' is not valid XML: " + doc.ErrorStr());
  }
  XMLElement* root = doc.RootElement();
  if (root == nullptr || std::strcmp(root->Name(), "mujoco") != 0) {
    throw std::runtime_error(std::string(what) + " file '" + path +
                             "' is not MJCF: its root element must be <mujoco>");
  }
}

std::string known_arenas(const std::string& models_dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(models_dir) / "arenas", ec)) {
    if (entry.path().extension() == ".xml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "(none found in " + models_dir + "/arenas)" : out;
}

// Loads `arena` (a name, a path or a generated name) into doc; returns its file path, or the
// name for a generated arena (for messages).
std::string load_arena(XMLDocument& doc, const std::string& arena, const std::string& models_dir) {
  const std::string path = resolve_arena_path(arena, models_dir);
  if (!path.empty()) {
    load_xml(doc, path, "arena");
    return path;
  }
  const std::string xml = generated_arena_xml(*generated_arena_size(arena));
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error("generated arena '" + arena + "' is not valid XML: " + doc.ErrorStr());
  }
  return arena;
}

maps::GridSpec parse_grid(const XMLDocument& doc, const std::string& path) {
  const XMLElement* custom = doc.RootElement()->FirstChildElement("custom");
  const XMLElement* numeric = nullptr;
  for (; custom != nullptr && numeric == nullptr; custom = custom->NextSiblingElement("custom")) {
    for (const XMLElement* n = custom->FirstChildElement("numeric"); n != nullptr;
         n = n->NextSiblingElement("numeric")) {
      const char* name = n->Attribute("name");
      if (name != nullptr && std::strcmp(name, "garcia_grid") == 0) numeric = n;
    }
  }
  const std::string how =
      "; declare it as <custom><numeric name=\"garcia_grid\" data=\"rows cols square_m x0 y0 "
      "[z0]\"/></custom>";
  if (numeric == nullptr) {
    throw std::invalid_argument("arena '" + path + "' declares no grid" + how);
  }
  const char* data = numeric->Attribute("data");
  std::vector<double> v;
  std::istringstream in(data != nullptr ? data : "");
  for (double x; in >> x;) v.push_back(x);
  if (!in.eof() || v.size() < 5 || v.size() > 6) {
    throw std::invalid_argument("arena '" + path + "': garcia_grid data \"" +
                                (data != nullptr ? data : "") + "\" must be 5 or 6 numbers" + how);
  }
  maps::GridSpec g;
  g.rows = static_cast<int>(v[0]);
  g.cols = static_cast<int>(v[1]);
  g.square = v[2];
  g.origin_x = v[3];
  g.origin_y = v[4];
  g.surface_z = v.size() > 5 ? v[5] : 0.0;
  if (g.rows != v[0] || g.cols != v[1] || g.rows < 1 || g.cols < 1 || g.rows > 1000 ||
      g.cols > 1000) {
    throw std::invalid_argument("arena '" + path +
                                "': garcia_grid rows and cols must be whole numbers 1..1000");
  }
  if (!(g.square > 0) || !std::isfinite(g.origin_x) || !std::isfinite(g.origin_y) ||
      !std::isfinite(g.surface_z)) {
    throw std::invalid_argument("arena '" + path +
                                "': garcia_grid square must be > 0 and the origin finite");
  }
  return g;
}

std::string fmt(double x) {
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}

// Checks names, cells and poses; fills in default names. Throws on the first problem.
std::vector<RobotPlacement> check_placements(const SceneSpec& spec, const maps::GridSpec& grid,
                                             const std::string& arena) {
  std::vector<RobotPlacement> out = spec.robots;
  std::map<std::string, size_t> names;
  std::map<std::pair<int, int>, std::string> cells;
  for (size_t i = 0; i < out.size(); ++i) {
    RobotPlacement& p = out[i];
    if (p.name.empty()) p.name = "r" + std::to_string(i);
    if (p.name.find_first_of("/ \"<>&") != std::string::npos) {
      throw std::invalid_argument("robot name '" + p.name +
                                  "' may not contain '/', spaces, quotes or <>&");
    }
    if (!names.emplace(p.name, i).second) {
      throw std::invalid_argument("two robots are named '" + p.name + "'; names must be unique");
    }
    Cell cell = p.cell;
    if (p.pose) {
      if (!std::isfinite(p.pose->x) || !std::isfinite(p.pose->y) || !std::isfinite(p.pose->yaw)) {
        throw std::invalid_argument("robot " + p.name + ": start pose is not finite");
      }
      cell = grid.cell_of(p.pose->x, p.pose->y);
      if (!grid.contains(cell)) {
        throw std::invalid_argument("robot " + p.name + " at (" + fmt(p.pose->x) + ", " +
                                    fmt(p.pose->y) + ") m is outside the map of arena '" + arena +
                                    "' (" + grid.describe() + ")");
      }
    } else {
      if (!std::isfinite(p.yaw)) {
        throw std::invalid_argument("robot " + p.name + ": start heading is not finite");
      }
      if (!grid.contains(cell)) {
        throw std::invalid_argument("robot " + p.name + " at cell (" + std::to_string(cell.row) +
                                    ", " + std::to_string(cell.col) +
                                    ") is outside the map of arena '" + arena + "' (" +
                                    grid.describe() + ": rows 0.." + std::to_string(grid.rows - 1) +
                                    ", cols 0.." + std::to_string(grid.cols - 1) + ")");
      }
      p.pose = Pose2{grid.cell_center_x(cell.col), grid.cell_center_y(cell.row), p.yaw};
    }
    auto [it, fresh] = cells.emplace(std::make_pair(cell.row, cell.col), p.name);
    if (!fresh) {
      throw std::invalid_argument("robots " + it->second + " and " + p.name +
                                  " are both placed in cell (" + std::to_string(cell.row) + ", " +
                                  std::to_string(cell.col) + "); give each robot its own cell");
    }
  }
  return out;
}

// Why MuJoCo 2.2.2 could not allocate the scene's mjData, and how many robots would fit: it
// sizes efc_J, efc_JT and their column indices as njmax x nv and efc_AR as njmax x njmax
// (24 nv + 12 njmax bytes per row) in one buffer whose size is an int (< 2 GiB).
std::string data_limit_note(const SceneSpec& spec) {
  const int extra = std::max(0, spec.extra_contacts_per_robot);
  auto bytes = [&](double n) {
    const double njmax = 256 + n * (2 * 3 + 1 + 3 * extra), nv = 8 * n;  // 8 dofs per Garcia
    const double nbody = 3 * n + 64;
    return njmax * (24 * nv + 12 * njmax) + 8 * (100000 + 200 * njmax + nbody * nbody / 2);
  };
  int fit = 0;
  while (bytes(fit + 1) < 2147483647.0 * 0.98) ++fit;
  return "; MuJoCo 2.2.2 allocates dense constraint arrays (njmax x nv and njmax x njmax, about " +
         std::to_string(static_cast<long long>(bytes(static_cast<double>(spec.robots.size())) /
                                               (1024 * 1024))) +
         " MB here) in one buffer of less than 2048 MB: about " + std::to_string(fit) +
         " robots fit in one scene with " + std::to_string(extra) +
         " extra contact(s) per robot; a larger team runs with the arena cut into tiles, each "
         "its own model (--tiles auto, scenario physics.tiles)";
}

}  // namespace

std::string default_models_dir() {
  return models_dir_or_throw();
}

std::string resolve_arena_path(const std::string& arena, const std::string& models_dir) {
  if (arena.empty()) throw std::invalid_argument("no arena given: use a name such as thesis-10x8");
  const bool is_path = arena.find('/') != std::string::npos ||
                       (arena.size() > 4 && arena.substr(arena.size() - 4) == ".xml");
  if (is_path) {
    if (!fs::exists(arena)) {
      throw std::invalid_argument("arena file '" + arena + "' does not exist");
    }
    return arena;
  }
  fs::path p = fs::path(models_dir) / "arenas" / (arena + ".xml");
  if (fs::exists(p)) return p.string();
  if (generated_arena_size(arena)) return "";  // throws for open-RxC out of range
  throw std::invalid_argument("unknown arena '" + arena + "' (no file " + p.string() +
                              "); known arenas: " + known_arenas(models_dir) + ", " +
                              kGeneratedArenaPattern + " (generated, R and C 1.." +
                              std::to_string(kMaxGeneratedSide) +
                              "); or give a path to an .xml file");
}

maps::GridSpec read_arena_grid(const std::string& arena_path) {
  XMLDocument doc;
  load_xml(doc, arena_path, "arena");
  return parse_grid(doc, arena_path);
}

maps::GridSpec arena_grid(const std::string& arena, const std::string& models_dir) {
  XMLDocument doc;
  const std::string label = load_arena(doc, arena, models_dir);
  return parse_grid(doc, label);
}

std::string arena_stem(const std::string& arena, const std::string& models_dir) {
  const std::string path = resolve_arena_path(arena, models_dir);
  return path.empty() ? arena : fs::path(path).stem().string();
}

namespace {

// "x y z" into out[0..2] (what a stream reads of it; missing numbers stay as they were).
void read_xyz(const char* text, double out[3]) {
  std::istringstream in(text);
  in >> out[0] >> out[1] >> out[2];
}

// The template's <worldbody><body name="garcia">; throws naming the file when there is none.
XMLElement* template_body(XMLElement* troot, const std::string& robot_path) {
  XMLElement* twb = troot->FirstChildElement("worldbody");
  XMLElement* tbody = twb != nullptr ? twb->FirstChildElement("body") : nullptr;
  while (tbody != nullptr && (tbody->Attribute("name") == nullptr ||
                              std::strcmp(tbody->Attribute("name"), "garcia") != 0)) {
    tbody = tbody->NextSiblingElement("body");
  }
  if (tbody == nullptr) {
    throw std::runtime_error("robot model '" + robot_path +
                             "' has no <worldbody><body name=\"garcia\">");
  }
  return tbody;
}

// The arena's <compiler> (asset directories: its own, as the scene loads from memory),
// <option> (timestep, integrator, cone, solver) and <size> (the constraint budget and stack
// sized for `n` robots and the ghosts).
void set_compiler_and_size(XMLDocument& arena, const std::string& arena_path,
                           const SceneSpec& spec, int n) {
  XMLElement* root = arena.RootElement();
  if (root->FirstChildElement("include") != nullptr) {
    throw std::invalid_argument("arena '" + arena_path +
                                "' uses <include>; compose arenas as one file");
  }
  // Relative asset paths in the arena refer to its own directory (the scene loads from memory).
  const std::string arena_dir = fs::absolute(arena_path).parent_path().string();
  XMLElement* compiler = child(arena, root, "compiler", true);
  if (compiler->Attribute("meshdir") == nullptr)
    compiler->SetAttribute("meshdir", arena_dir.c_str());
  if (compiler->Attribute("texturedir") == nullptr) {
    compiler->SetAttribute("texturedir", arena_dir.c_str());
  }

  // Physics options and the constraint budget sized for N robots.
  XMLElement* option = child(arena, root, "option", true);
  option->SetAttribute("timestep", fmt(spec.timestep).c_str());
  // Semi-implicit Euler: MuJoCo 2.2.2's implicit integrator uses dense nv x nv derivatives and
  // costs O(N^2) per step; the wheel servo is kept stable by the motor armature instead.
  option->SetAttribute("integrator", "Euler");
  option->SetAttribute("cone", "elliptic");
  // CG: MuJoCo 2.2.2's Newton solver factors a dense nv x nv Hessian (O(N^2) memory, O(N^3)).
  option->SetAttribute("solver", "CG");
  const int extra = std::max(0, spec.extra_contacts_per_robot);
  // Measured (`arena bench physics`, maxuse_con / maxuse_efc): robots on the floor use exactly
  // 3 contacts and 7 rows each (wheels condim 3 = 3 rows in the elliptic cone, caster condim 1 =
  // 1 row); the rest is for walls and other robots (3 rows per contact) plus a fixed reserve
  // for a few box-box collisions (up to 8 contacts each). MuJoCo 2.2.2 allocates njmax x nv
  // and njmax x njmax arrays, so every row per robot costs memory that grows as N^2.
  const int nconmax = 64 + n * (3 + extra);
  const int njmax = 256 + n * (2 * 3 + 1 + 3 * extra);
  XMLElement* size = child(arena, root, "size", true);
  size->SetAttribute("nconmax", nconmax);
  size->SetAttribute("njmax", njmax);
  // MuJoCo's automatic stack is ~5 (njmax + nv)^2 numbers (GBs at 400 robots); CG needs ~70 per
  // constraint row (measured with mjData::maxuse_stack), so allow 200 per row.
  // Its collision broad phase also takes about one int per body pair from the stack (nbody^2
  // / 2 ints, found at 1,000 robots: "Stack overflow" while compiling), so allow nbody^2 / 2
  // numbers for that (3 bodies per robot, a reserve for the arena's).
  const long long nbody = 3LL * n + std::max(0, spec.ghosts) + 64;
  size->SetAttribute("nstack",
                     static_cast<std::int64_t>(100000 + 200LL * njmax + nbody * nbody / 2));
}

// The template's <default> and <asset> children, once, into the arena.
void copy_template_defaults(XMLDocument& arena, XMLElement* troot) {
  XMLElement* root = arena.RootElement();
  if (XMLElement* tdef = troot->FirstChildElement("default")) {
    XMLElement* def = child(arena, root, "default", true);
    for (XMLElement* c = tdef->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
      def->InsertEndChild(c->DeepClone(&arena));
    }
  }
  if (XMLElement* tasset = troot->FirstChildElement("asset")) {
    XMLElement* asset = child(arena, root, "asset", false);
    for (XMLElement* c = tasset->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
      asset->InsertEndChild(c->DeepClone(&arena));
    }
  }
}

// One copy of the template body per robot, its names prefixed "<name>/", at its pose and
// `z`, with its actuators (unless the World applies torque itself), sensors, tendons,
// equalities and contact pairs.
void add_robots(XMLDocument& arena, XMLElement* wb, XMLElement* troot, const XMLElement* tbody,
                const std::vector<RobotPlacement>& robots, double z, WheelDrive wheels) {
  XMLElement* root = arena.RootElement();
  for (const RobotPlacement& p : robots) {
    const std::string prefix = p.name + "/";
    XMLElement* body = tbody->DeepClone(&arena)->ToElement();
    prefix_names(body, prefix);
    body->SetAttribute("pos", (fmt(p.pose->x) + " " + fmt(p.pose->y) + " " + fmt(z)).c_str());
    body->SetAttribute(
        "quat",
        ("" + fmt(std::cos(p.pose->yaw / 2)) + " 0 0 " + fmt(std::sin(p.pose->yaw / 2))).c_str());
    wb->InsertEndChild(body);
    for (const char* section : {"actuator", "sensor", "tendon", "equality", "contact"}) {
      XMLElement* ts = troot->FirstChildElement(section);
      if (ts == nullptr) continue;
      // Applied torque: the World runs the actuators' servo itself (physics/wheel_motor.h).
      if (wheels == WheelDrive::kAppliedTorque && std::strcmp(section, "actuator") == 0) {
        continue;
      }
      XMLElement* s = child(arena, root, section, false);
      for (XMLElement* c = ts->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
        XMLElement* copy = c->DeepClone(&arena)->ToElement();
        prefix_names(copy, prefix);
        s->InsertEndChild(copy);
      }
    }
  }
}

// Ghosts: a mocap body per ghost with the template's chassis and ray-visible geoms (child
// bodies flattened into it by their offsets), no joints, sites or ground-touching geoms
// (contype 2: the wheels and the caster), parked high above the arena's north-west corner.
void add_ghosts(XMLDocument& arena, XMLElement* wb, const XMLElement* tbody,
                const maps::GridSpec& grid, int ghosts) {
  if (ghosts < 0) throw std::invalid_argument("ghost count must be >= 0");
  for (int j = 0; j < ghosts; ++j) {
    XMLElement* g = arena.NewElement("body");
    g->SetAttribute("name", ("g" + std::to_string(j)).c_str());
    g->SetAttribute("mocap", "true");
    if (const char* cc = tbody->Attribute("childclass")) g->SetAttribute("childclass", cc);
    g->SetAttribute("pos", (fmt(grid.origin_x - 10.0 - j) + " " + fmt(grid.origin_y + 10.0) + " " +
                            fmt(grid.surface_z + 5.0))
                               .c_str());
    auto keep = [&](const XMLElement* geom, const double off[3]) {
      const char* cls = geom->Attribute("class");
      if (cls != nullptr && std::strcmp(cls, "garcia_wheel") == 0) return;
      if (const char* ct = geom->Attribute("contype"); ct != nullptr && std::strcmp(ct, "2") == 0) {
        return;
      }
      XMLElement* copy = geom->DeepClone(&arena)->ToElement();
      double pos[3] = {0, 0, 0};
      if (const char* gp = geom->Attribute("pos")) read_xyz(gp, pos);
      copy->SetAttribute(
          "pos",
          (fmt(pos[0] + off[0]) + " " + fmt(pos[1] + off[1]) + " " + fmt(pos[2] + off[2])).c_str());
      copy->DeleteAttribute("name");
      g->InsertEndChild(copy);
    };
    const double none[3] = {0, 0, 0};
    for (const XMLElement* c = tbody->FirstChildElement("geom"); c != nullptr;
         c = c->NextSiblingElement("geom")) {
      keep(c, none);
    }
    for (const XMLElement* b = tbody->FirstChildElement("body"); b != nullptr;
         b = b->NextSiblingElement("body")) {
      double off[3] = {0, 0, 0};
      if (const char* bp = b->Attribute("pos")) read_xyz(bp, off);
      for (const XMLElement* c = b->FirstChildElement("geom"); c != nullptr;
           c = c->NextSiblingElement("geom")) {
        keep(c, off);
      }
    }
    wb->InsertEndChild(g);
  }
}

}  // namespace

std::string compose_scene_xml(const SceneSpec& spec, maps::GridSpec* grid_out) {
  const std::string models_dir = spec.models_dir.empty() ? default_models_dir() : spec.models_dir;
  XMLDocument arena;
  const std::string arena_path = load_arena(arena, spec.arena, models_dir);
  if (!(spec.timestep > 0) || spec.timestep > 0.02) {
    throw std::invalid_argument("physics timestep must be in (0, 0.02] s (got " +
                                fmt(spec.timestep) + ")");
  }
  const maps::GridSpec grid = parse_grid(arena, arena_path);
  const std::vector<RobotPlacement> robots = check_placements(spec, grid, spec.arena);

  XMLDocument tmpl;
  const std::string robot_path = (fs::path(models_dir) / "garcia.xml").string();
  load_xml(tmpl, robot_path, "robot model");
  XMLElement* troot = tmpl.RootElement();
  const XMLElement* tbody = template_body(troot, robot_path);
  double tpos[3] = {0, 0, 0};
  if (const char* pos = tbody->Attribute("pos")) read_xyz(pos, tpos);

  set_compiler_and_size(arena, arena_path, spec, static_cast<int>(robots.size()));
  copy_template_defaults(arena, troot);
  XMLElement* wb = child(arena, arena.RootElement(), "worldbody", false);
  add_robots(arena, wb, troot, tbody, robots, grid.surface_z + tpos[2], spec.wheels);
  add_ghosts(arena, wb, tbody, grid, spec.ghosts);

  tinyxml2::XMLPrinter printer;
  arena.Print(&printer);
  if (grid_out != nullptr) *grid_out = grid;
  return printer.CStr();
}

Scene build_scene(const SceneSpec& spec) {
  Scene scene;
  scene.xml = compose_scene_xml(spec, &scene.grid);
  const std::string models_dir = spec.models_dir.empty() ? default_models_dir() : spec.models_dir;
  scene.arena_name = arena_stem(spec.arena, models_dir);

  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* kFile = "garcia_scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), kFile, static_cast<int>(scene.xml.size())) != 0) {
    throw std::runtime_error("cannot create the in-memory scene file");
  }
  const int idx = mj_findFileVFS(vfs.get(), kFile);
  std::memcpy(vfs->filedata[idx], scene.xml.data(), scene.xml.size());
  char error[1024] = "";
  scene.model.reset(mj_loadXML(kFile, vfs.get(), error, sizeof error));
  mj_deleteVFS(vfs.get());
  if (!scene.model) {
    std::string why;
    if (std::strstr(error, "could not create mjData") != nullptr) why = data_limit_note(spec);
    throw std::runtime_error("arena '" + spec.arena + "' with " +
                             std::to_string(spec.robots.size()) +
                             " robots does not compile in MuJoCo: " + error + why);
  }
  const mjModel* m = scene.model.get();

  const std::vector<RobotPlacement> robots = check_placements(spec, scene.grid, spec.arena);
  // The servo of each wheel, as the template's own actuators compile (same gains either way).
  const std::string robot_path = (fs::path(models_dir) / "garcia.xml").string();
  const char* motors[2] = {"left_motor", "right_motor"};
  const WheelMotorParams motor[2] = {read_wheel_motor(robot_path, motors[0]),
                                     read_wheel_motor(robot_path, motors[1])};
  auto id = [&](mjtObj type, const std::string& name) {
    int i = mj_name2id(m, type, name.c_str());
    if (i < 0) {
      throw std::runtime_error("robot model lacks '" + name + "' (" + mju_type2Str(type) +
                               "); is models/garcia.xml intact?");
    }
    return i;
  };
  for (const RobotPlacement& p : robots) {
    RobotIds r;
    r.name = p.name;
    const std::string pre = p.name + "/";
    r.body = id(mjOBJ_BODY, pre + "garcia");
    const int root = id(mjOBJ_JOINT, pre + "root");
    r.qpos_adr = m->jnt_qposadr[root];
    r.dof_adr = m->jnt_dofadr[root];
    const char* wheels[2] = {"left_wheel", "right_wheel"};
    const char* edges[2] = {"edge_left", "edge_right"};
    for (int s = 0; s < 2; ++s) {
      const int j = id(mjOBJ_JOINT, pre + wheels[s]);
      r.wheel_qpos[s] = m->jnt_qposadr[j];
      r.wheel_dof[s] = m->jnt_dofadr[j];
      if (spec.wheels == WheelDrive::kMujocoActuators) {
        r.actuator[s] = id(mjOBJ_ACTUATOR, pre + motors[s]);
      }
      r.motor[s] = motor[s];
      r.edge_site[s] = id(mjOBJ_SITE, pre + edges[s]);
    }
    for (int k = 0; k < kNumRangers; ++k) r.ranger_site[k] = id(mjOBJ_SITE, pre + kRangerSites[k]);
    r.chassis_geom = id(mjOBJ_GEOM, pre + "chassis");
    r.geom_begin = m->ngeom;
    r.geom_end = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->body_rootid[m->geom_bodyid[g]] == r.body) {
        r.geom_begin = std::min(r.geom_begin, g);
        r.geom_end = std::max(r.geom_end, g + 1);
      }
    }
    r.start = *p.pose;
    scene.robots.push_back(r);
  }
  for (int j = 0; j < spec.ghosts; ++j) {
    GhostIds gh;
    gh.body = id(mjOBJ_BODY, "g" + std::to_string(j));
    gh.mocap = m->body_mocapid[gh.body];
    gh.geom_begin = m->body_geomadr[gh.body];
    gh.geom_end = gh.geom_begin + m->body_geomnum[gh.body];
    scene.ghosts.push_back(gh);
  }
  return scene;
}

std::vector<RobotPlacement> resolve_placements(const SceneSpec& spec) {
  const std::string models_dir = spec.models_dir.empty() ? default_models_dir() : spec.models_dir;
  return check_placements(spec, arena_grid(spec.arena, models_dir), spec.arena);
}

}  // namespace garcia

#include "cli/host_console.h"

#include <algorithm>
#include <cctype>

#include "agents/map_drawing.h"

namespace garcia::cli {

namespace {
std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}
bool parse_nonneg(const std::string& s, int* out) {
  if (s.empty() || s.size() > 6) return false;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  *out = std::stoi(s);
  return true;
}
}  // namespace

HostConsole::HostConsole(agents::HostController& host, ConsoleNetInfo net, std::istream& in,
                         std::ostream& out)
    : host_(host), net_(std::move(net)), in_(in), out_(out) {}

std::optional<std::string> HostConsole::word() {
  std::string w;
  if (!(in_ >> w)) return std::nullopt;
  return w;
}

std::optional<int> HostConsole::read_index(int max, const std::string& prompt,
                                           const std::string& escape) {
  for (;;) {
    std::optional<std::string> w = word();
    if (!w || *w == escape) return std::nullopt;
    int v = 0;
    if (!parse_nonneg(*w, &v)) {
      out_ << "Whoah there! " << *w << " is not a non-negative integer.  Please try again. \n"
           << prompt << " (a non-negative integer): " << std::flush;
    } else if (v >= max) {
      out_ << "Whoah there! " << *w << " is not within the scope. Please try again. \n"
           << prompt << " (a non-negative integer): " << std::flush;
    } else {
      return v;
    }
  }
}

int HostConsole::run() {
  net_info();
  for (;;) {
    menu();
    std::optional<std::string> w = word();
    if (!w) break;
    char c = static_cast<char>(std::toupper(static_cast<unsigned char>((*w)[0])));
    if (w->size() != 1) c = '?';
    switch (c) {
      case 'T':
        send_tcp(false);
        break;
      case 'U':
        send_udp();
        break;
      case 'A':
        send_tcp(true);
        break;
      case 'R':
        show_robots(false);
        break;
      case 'L':
        show_robots(true);
        break;
      case 'N':
        net_info();
        break;
      case 'B':
        build_map();
        break;
      case 'S':
        set_locations();
        break;
      case 'M':
        show_map();
        break;
      case 'X':
        out_ << "\n" << std::flush;
        return 0;
      default:
        out_ << "\n\n**Not a valid menu choice**\n" << std::endl;
    }
    out_ << "\n\n" << std::endl;
  }
  return 0;
}

void HostConsole::menu() {
  out_ << "Controller Menu\n"
       << "____________________________________\n"
       << " t -- send TCP message to a specific robot\n"
       << " u -- send UDP message to all robots\n"
       << " a -- send TCP message to all robots\n\n"
       << " --DISPLAY ROBOTS----------------\n"
       << " r -- display all known robots on network (long)\n"
       << " l -- list all known robots (short)\n\n"
       << " --MAP----------------\n"
       << " b -- build map\n"
       << " m -- show map (with robots/targets)\n"
       << " s -- set locations (robots and/or targets)\n\n"
       << " --OTHER----------------\n"
       << " n -- display network information\n"
       << " x -- exit controller program\n"
       << "____________________________________\n"
       << "Please select from above: " << std::flush;
}

void HostConsole::net_info() {
  out_ << "\n__________________________________________________\n"
       << "|              Network Information               |\n"
       << "|================================================|\n\n"
       << " Ready to broadcast and receive packets.\n"
       << "   Running on Host Name: " << net_.hostname << "\n"
       << "           With Address: " << net_.address << "\n"
       << " Broadcasting UDP on Address: " << net_.broadcast << "\n"
       << "             UDP On Port: " << net_.udp_port << "\n"
       << "             TCP On Port: " << net_.tcp_port << "\n"
       << std::endl;
}

void HostConsole::show_robots(bool short_list) {
  agents::HostCore s = host_.snapshot();
  if (!short_list) out_ << "\n| DISPLAY all known robots |\n\n";
  if (s.robots().empty()) {
    out_ << "\n\nNo robots known at this time\n";
    return;
  }
  out_ << "[[ " << s.robots().size() << " robot(s) known ]] \n\n";
  for (size_t i = 0; i < s.robots().size(); ++i) {
    const agents::TrackedRobot& r = s.robots()[i];
    if (short_list) {
      out_ << "[" << i << "] IP: " << r.address << " Loc: " << r.cell.row << "-" << r.cell.col
           << " (ROW: " << r.cell.row << " COL: " << r.cell.col << ")\n";
    } else {
      out_ << "[" << i << "]\n\nIP Address      : " << r.address << "\nName            : unknown"
           << "\nDirection Facing: " << net::dir_name(r.dir) << "\nLocation        : " << r.cell.row
           << "-" << r.cell.col << " (ROW: " << r.cell.row << " COL: " << r.cell.col << ")\n";
    }
  }
  out_ << std::flush;
}

std::optional<net::Body> HostConsole::typed_message(const std::string& text, int which,
                                                    bool to_all) {
  agents::HostCore s = host_.snapshot();
  const std::string t = lower(text);
  if (t == "begin") return net::ControlBegin{};
  if (t == "stop") return net::ControlStop{};
  if (t == "quit") return net::ControlQuit{};
  if (t == "map") {
    if (s.map_rows() > 0) return net::ControlMap{s.map_rows(), s.map_cols()};
    out_ << "\n\nNo valid map exists. You will need to build one before sending a map\n";
    return std::nullopt;
  }
  if (t == "tar") {
    if (!s.targets().empty()) return net::ControlTar{s.targets()};
    out_ << "\n\nNo targets set. Use 's' then 't' to set them first\n";
    return std::nullopt;
  }
  if (t == "loc") {
    if (s.map_rows() == 0) {
      out_ << "\n\nNo valid map exists. You will need to build one before sending a location\n";
      return std::nullopt;
    }
    if (to_all || which < 0) {
      out_ << "\n\nLOC not sent. To send each robot its own LOC, please use the Set/Send "
              "Location interface.\n";
      return std::nullopt;
    }
    const agents::TrackedRobot& r = s.robots().at(static_cast<size_t>(which));
    return net::ControlLoc{r.cell, r.dir};
  }
  out_ << "\n\n'" << text << "' is not a message this host sends; type begin, stop, quit, map, "
       << "loc or tar\n";
  return std::nullopt;
}

void HostConsole::send_tcp(bool to_all) {
  out_ << "\n| SEND TCP msg to robot(s) |\n\n";
  agents::HostCore s = host_.snapshot();
  if (s.robots().empty()) {
    out_ << "No robots known at this time\n";
    return;
  }
  int which = -1;
  if (!to_all) {
    show_robots(true);
    out_ << "\nEnter index of robot to send message to (an integer), or x to return to the "
            "menu.\n(e.g. enter 2 [2] == third robot): "
         << std::flush;
    std::optional<int> w =
        read_index(static_cast<int>(s.robots().size()), "Enter index of robot", "x");
    if (!w) return;
    which = *w;
  }
  out_ << "___________________________________________\n"
       << " Please enter the message to send\n"
       << " (begin, stop, quit, map, loc, tar)\n"
       << "---> " << std::flush;
  std::optional<std::string> text = word();
  if (!text) return;
  std::optional<net::Body> body = typed_message(*text, which, to_all);
  if (!body) return;
  host_.with_core([&](agents::HostCore& h, SimNanos) {
    if (to_all) {
      h.send_tcp_all(*body);
    } else {
      h.send_tcp(h.robots().at(static_cast<size_t>(which)).address, *body);
    }
  });
  out_ << "...sending message to "
       << (to_all ? "all known robots" : s.robots()[static_cast<size_t>(which)].address)
       << "...OK\n";
}

void HostConsole::send_udp() {
  out_ << "\n| SEND UDP msg to all robots |\n\n";
  agents::HostCore s = host_.snapshot();
  if (s.robots().empty()) {
    out_ << "No robots known at this time\n";
    return;
  }
  out_ << " There are " << s.robots().size() << " known robots\n"
       << " Please enter the message to send:\n"
       << std::flush;
  std::optional<std::string> text = word();
  if (!text) return;
  std::optional<net::Body> body = typed_message(*text, -1, true);
  if (!body) return;
  host_.with_core([&](agents::HostCore& h, SimNanos) { h.broadcast(*body); });
  out_ << "\n\n****** UDP MSG BEING BROADCAST by me (" << net_.address << ")\n";
}

void HostConsole::build_map() {
  out_ << "\n| Build the map |\n\n\nEnter # of rows (an integer), or x to return to the menu: "
       << std::flush;
  std::optional<int> rows = read_index(net::kMaxRowsCols + 1, "Enter # of rows", "x");
  if (!rows) return;
  out_ << "\nEnter # of columns (an integer), or x to return to the menu: " << std::flush;
  std::optional<int> cols = read_index(net::kMaxRowsCols + 1, "Enter # of columns", "x");
  if (!cols) return;
  if (*rows < 1 || *cols < 1) {
    out_ << "\n\nA map needs at least one row and one column; not built\n";
    return;
  }
  out_ << "\n\nCreating the map of size " << *rows << " x " << *cols << "...";
  host_.with_core([&](agents::HostCore& h, SimNanos) { h.build_map(*rows, *cols); });
  out_ << "\nBroadcasting map " << *rows << "x" << *cols << std::endl;
}

void HostConsole::show_map() {
  agents::HostCore s = host_.snapshot();
  std::vector<net::Cell> robots;
  for (const auto& r : s.robots()) robots.push_back(r.cell);
  out_ << agents::draw_map(s.map_rows(), s.map_cols(), robots, s.targets()) << std::flush;
}

void HostConsole::set_locations() {
  if (host_.snapshot().map_rows() == 0) {
    out_ << "\n\nNo valid map exists. You will need to build one before robots and targets can "
            "be assigned locations\n";
    return;
  }
  for (;;) {
    out_ << "\n| Set Location(s) of Robots and/or Targets |\n\n"
         << " r -- set robot(s) location(s)\n"
         << " t -- set target(s) locations(s)\n"
         << "      (note: this clears all known targets)\n"
         << " x -- exit back to menu\n"
         << "Please select r, t or x: " << std::flush;
    std::optional<std::string> w = word();
    if (!w || *w == "x") return;
    if (*w == "r") {
      int n = static_cast<int>(host_.snapshot().robots().size());
      if (n == 0) {
        out_ << "\n\nNo robots known at this time\n";
        continue;
      }
      agents::HostCore s = host_.snapshot();
      out_ << "\nOK Let's set the locations of the robots.\n (Type s to skip that robot at "
              "either prompt for ROW or COL)\n\nMap's Size:"
           << s.map_rows() << " x " << s.map_cols() << " # of Robots: " << n;
      for (int i = 0; i < n; ++i) set_robot_location(i);
    } else if (*w == "t") {
      set_targets();
    } else {
      out_ << "\n\n**Not a valid menu choice**\n\n";
    }
  }
}

void HostConsole::set_robot_location(int which) {
  agents::HostCore s = host_.snapshot();
  const agents::TrackedRobot r = s.robots().at(static_cast<size_t>(which));
  out_ << "\n[" << which << "] IP: " << r.address << " Current Loc: " << r.cell.row << "-"
       << r.cell.col << " (facing " << net::dir_name(r.dir)
       << ")\n\nROW (or s to skip):" << std::flush;
  std::optional<int> row = read_index(s.map_rows(), "ROW (or s to skip)", "s");
  if (!row) return;
  out_ << "\nCOL (or s to skip):" << std::flush;
  std::optional<int> col = read_index(s.map_cols(), "COL (or s to skip)", "s");
  if (!col) return;
  std::optional<net::Dir> dir;
  while (!dir) {
    out_ << "\nStarting Direction (n,s,e,w):" << std::flush;
    std::optional<std::string> d = word();
    if (!d) return;
    std::string up = *d;
    std::transform(up.begin(), up.end(), up.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    if (up == "U") up = "u";
    dir = net::parse_dir(up);
    if (!dir) out_ << "Whoah there! " << *d << " is not one of N NE E SE S SW W NW u.";
  }
  host_.with_core([&](agents::HostCore& h, SimNanos) {
    h.set_robot_location(r.address, net::Cell{*row, *col}, *dir);
  });
  out_ << "...sending location to " << r.address << "......DONE";
}

void HostConsole::set_targets() {
  agents::HostCore s = host_.snapshot();
  out_ << "\nOK Let's set the locations of the targets.\n (or type d when done, to return to "
          "the menu)\n\n";
  std::vector<net::Cell> targets;
  for (;;) {
    out_ << "\nTarget [" << targets.size() << "] \n\nROW (or d when done):" << std::flush;
    std::optional<int> row = read_index(s.map_rows(), "ROW (or d when done)", "d");
    if (!row) break;
    out_ << "\nCOL (or d when done):" << std::flush;
    std::optional<int> col = read_index(s.map_cols(), "COL (or d when done)", "d");
    if (!col) break;
    targets.push_back({*row, *col});
  }
  if (targets.empty()) {  // the listing clears the targets first and sends nothing
    host_.with_core([](agents::HostCore& h, SimNanos) { h.set_targets({}); });
    return;
  }
  out_ << "...sending targets to all robots...";
  host_.with_core([&](agents::HostCore& h, SimNanos) { h.set_targets(targets); });
  out_ << "DONE\n" << std::flush;
}

}  // namespace garcia::cli

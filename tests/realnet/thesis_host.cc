// thesis_host: a host (controller) program written for the real-network tests, in the manner
// of the thesis's AppController (Appendix A): it speaks only docs/protocol.md over raw POSIX
// sockets, independently of the project's net library.
//
//   MAP by UDP broadcast, LOC and TAR to each robot by one-shot TCP, BEGIN by broadcast, then
//   it watches beacons (BEACON|ip|LOC|r|c|d) until every robot reports a new LOC on a target
//   (or a timeout), then QUIT by broadcast. It writes a JSON report of what it saw.
//
//   --rounds N drives a mission as an operator would: after the robots arrived, the next
//   round's TAR lists the targets no robot has stood on yet, then BEGIN again, until none is
//   left or N rounds have run (the `on-idle` policy of docs/missions.md, from outside).
//
// Exit status: 0 when the robots arrived, 1 on timeout or a failed send, 2 on bad arguments.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "raw_wire.h"

namespace {

using nlohmann::json;
using realnet::Clock;

struct Cell {
  int row = 0;  // grid row (grows South)
  int col = 0;  // grid column (grows East)
  bool operator==(const Cell&) const = default;
  auto operator<=>(const Cell&) const = default;
};

struct Robot {
  std::string ip;         // the robot's address (field 1 of its messages)
  Cell start;             // LOC the host sends
  std::string dir = "N";  // facing the host sends
  bool heard = false;     // any beacon heard
  double first_heard_s = -1;
  int beacons = 0;               // beacons heard
  int beacons_with_loc = 0;      // beacons carrying LOC
  bool has_loc = false;          // last_loc valid
  Cell last_loc;                 // last LOC beaconed
  std::string last_dir;          // last direction beaconed
  bool loc_after_begin = false;  // a LOC beacon arrived after BEGIN
  double arrived_s = -1;         // when its last LOC became a target cell (after BEGIN)
};

// One decision round the host ran (--rounds).
struct Round {
  std::vector<Cell> targets;  // its TAR
  double begin_s = -1;        // BEGIN sent
  double end_s = -1;          // arrival seen (or the timeout)
  bool arrived = false;       // every robot that could stood on a distinct target of the TAR
  std::vector<Cell> reached;  // targets of the TAR robots stood on at its end
};

bool parse_int(const std::string& s, int* out) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *out);
  return !s.empty() && ec == std::errc() && end == s.data() + s.size();
}

Cell parse_cell(const std::string& text, const std::string& what) {
  const auto comma = text.find(',');
  Cell c;
  if (comma == std::string::npos || !parse_int(text.substr(0, comma), &c.row) ||
      !parse_int(text.substr(comma + 1), &c.col)) {
    throw CLI::ValidationError(what, "'" + text + "' is not ROW,COL");
  }
  return c;
}

// "IP=ROW,COL[,DIR]"
Robot parse_robot(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || !realnet::is_dotted_quad(text.substr(0, eq))) {
    throw CLI::ValidationError("--robot", "'" + text + "' is not IP=ROW,COL[,DIR]");
  }
  Robot r;
  r.ip = text.substr(0, eq);
  std::string rest = text.substr(eq + 1);
  const auto second = rest.find(',', rest.find(',') + 1);
  if (second != std::string::npos) {
    r.dir = rest.substr(second + 1);
    rest = rest.substr(0, second);
  }
  r.start = parse_cell(rest, "--robot");
  return r;
}

class Host {
 public:
  Host(std::string ip, std::string broadcast, std::uint16_t udp_port, std::uint16_t tcp_port)
      : ip_(std::move(ip)),
        broadcast_(std::move(broadcast)),
        udp_port_(udp_port),
        tcp_port_(tcp_port),
        listen_(realnet::udp_socket("0.0.0.0", udp_port)),
        send_(realnet::udp_socket(ip_, 0)),
        t0_(Clock::now()) {}

  std::vector<Robot> robots;            // the team, as configured
  std::vector<Cell> targets;            // target cells
  json sent = json::array();            // every message sent
  json failures = json::array();        // failed sends
  std::set<std::string> other_senders;  // beacon senders not in the team
  int malformed = 0;                    // datagrams that were not a protocol message we know
  int control_heard = 0;                // CONTROL datagrams from other hosts
  bool begun = false;                   // BEGIN sent

  double now_s() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

  void broadcast(const std::string& body) {
    const std::string msg = "CONTROL|" + ip_ + "|" + body;  // sent with strlen(): no NUL
    realnet::udp_send(send_, broadcast_, udp_port_, msg);
    sent.push_back({{"t", now_s()}, {"via", "udp"}, {"to", broadcast_}, {"msg", msg}});
  }

  bool tcp(const Robot& r, const std::string& body, double retry_s) {
    const std::string msg = "CONTROL|" + ip_ + "|" + body;
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(retry_s));
    const std::string error = realnet::tcp_send_once(ip_, r.ip, tcp_port_, msg, deadline);
    if (!error.empty()) {
      failures.push_back({{"t", now_s()}, {"to", r.ip}, {"msg", msg}, {"error", error}});
      std::cerr << "thesis_host: TCP to " << r.ip << " failed: " << error << "\n";
      return false;
    }
    sent.push_back({{"t", now_s()}, {"via", "tcp"}, {"to", r.ip}, {"msg", msg}});
    return true;
  }

  // Handle incoming datagrams until `deadline` or until `done()` holds.
  template <typename Done>
  bool pump(Clock::time_point deadline, Done done) {
    while (!done()) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      if (left.count() <= 0) return false;
      if (auto d = realnet::udp_receive(listen_, std::min(left, std::chrono::milliseconds(200)))) {
        handle(realnet::c_string(d->bytes));
      }
    }
    return true;
  }

  // Every robot beaconed at least `beacons` times.
  bool all_heard(int beacons = 1) const {
    for (const Robot& r : robots) {
      if (!r.heard || r.beacons < beacons) return false;
    }
    return true;
  }

  // Distinct target cells occupied by robots' LOC beacons sent after BEGIN.
  std::size_t targets_reached() const {
    std::set<Cell> reached;
    const std::set<Cell> goal(targets.begin(), targets.end());
    for (const Robot& r : robots) {
      if (r.loc_after_begin && goal.count(r.last_loc)) reached.insert(r.last_loc);
    }
    return reached.size();
  }

  bool arrived() const {
    return targets_reached() ==
           std::min(robots.size(), std::set<Cell>(targets.begin(), targets.end()).size());
  }

  // The targets of this round robots stand on (LOC beaconed after BEGIN).
  std::vector<Cell> reached_cells() const {
    std::set<Cell> reached;
    const std::set<Cell> goal(targets.begin(), targets.end());
    for (const Robot& r : robots) {
      if (r.loc_after_begin && goal.count(r.last_loc)) reached.insert(r.last_loc);
    }
    return {reached.begin(), reached.end()};
  }

  // A new round: the LOCs heard so far belong to the last one.
  void new_round(const std::vector<Cell>& round_targets) {
    targets = round_targets;
    begun = false;
    for (Robot& r : robots) {
      r.loc_after_begin = false;
      r.arrived_s = -1;
    }
  }

 private:
  void handle(std::string_view message) {
    const auto f = realnet::split_fields(message);
    if (f.size() < 2 || !realnet::is_dotted_quad(f[1])) {
      ++malformed;
      return;
    }
    if (f[1] == ip_) return;  // IGNORE_SELF_BC
    if (f[0] == "CONTROL") {
      ++control_heard;
      return;
    }
    if (f[0] != "BEACON") {
      ++malformed;
      return;
    }
    Robot* robot = nullptr;
    for (Robot& r : robots) {
      if (r.ip == f[1]) robot = &r;
    }
    if (!robot) {
      other_senders.insert(f[1]);
      return;
    }
    if (!robot->heard) robot->first_heard_s = now_s();
    robot->heard = true;
    ++robot->beacons;
    if (f.size() == 2) return;
    Cell c;
    if (f.size() != 6 || f[2] != "LOC" || !parse_int(f[3], &c.row) || !parse_int(f[4], &c.col)) {
      ++malformed;
      return;
    }
    ++robot->beacons_with_loc;
    robot->has_loc = true;
    robot->last_loc = c;
    robot->last_dir = f[5];
    if (begun) {
      robot->loc_after_begin = true;
      const bool on_target = std::find(targets.begin(), targets.end(), c) != targets.end();
      if (on_target && robot->arrived_s < 0) robot->arrived_s = now_s();
      if (!on_target) robot->arrived_s = -1;
    }
  }

  std::string ip_;
  std::string broadcast_;
  std::uint16_t udp_port_;
  std::uint16_t tcp_port_;
  realnet::Fd listen_;  // 0.0.0.0:udp_port, hears beacons (SO_REUSEADDR, SO_BROADCAST)
  realnet::Fd send_;    // ip:ephemeral, broadcasts CONTROL datagrams from our own address
  Clock::time_point t0_;
};

Clock::time_point after(double seconds) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

json cell_json(const Cell& c) {
  return json::array({c.row, c.col});
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"thesis_host: a docs/protocol.md host for the real-network tests"};
  std::string ip, broadcast, report_path;
  int udp_port = 8025, tcp_port = 8100, rows = 0, cols = 0;
  std::vector<std::string> robot_specs, target_specs;
  double discover_s = 30, timeout_s = 120, gap_s = 0.3, settle_s = 0, tcp_retry_s = 10;
  int beacons = 1, rounds = 1;
  bool quit = true, quit_tcp = false;
  app.add_option("--ip", ip, "own address (field 1 of every CONTROL message)")->required();
  app.add_option("--broadcast", broadcast, "broadcast address for MAP/BEGIN/QUIT")->required();
  app.add_option("--udp-port", udp_port, "UDP port")->check(CLI::Range(1, 65535));
  app.add_option("--tcp-port", tcp_port, "TCP port")->check(CLI::Range(1, 65535));
  app.add_option("--rows", rows, "map rows")->required()->check(CLI::Range(1, 100));
  app.add_option("--cols", cols, "map cols")->required()->check(CLI::Range(1, 100));
  app.add_option("--robot", robot_specs, "IP=ROW,COL[,DIR] (repeat per robot)")->required();
  app.add_option("--target", target_specs, "ROW,COL (repeat per target)")->required();
  app.add_option("--discover-timeout", discover_s, "s to wait for every robot's beacon");
  app.add_option("--beacons", beacons,
                 "beacons to hear from every robot before MAP (2: a robot started after another "
                 "missed that one's first beacon, but not its second)")
      ->check(CLI::Range(1, 100));
  app.add_option("--timeout", timeout_s, "s to wait after BEGIN for the robots to arrive");
  app.add_option("--gap", gap_s, "s between the setup steps (the thesis's user typed them)");
  app.add_option("--settle", settle_s, "s the arrival must hold before QUIT (or the next round)");
  app.add_option("--rounds", rounds,
                 "rounds at most: after an arrival, TAR the targets no robot stood on yet and "
                 "BEGIN again, until none is left")
      ->check(CLI::Range(1, 100));
  app.add_option("--tcp-retry", tcp_retry_s, "s to retry a refused TCP connect");
  app.add_flag("!--no-quit", quit, "do not send QUIT at the end");
  app.add_flag("--quit-tcp", quit_tcp, "also send QUIT to each robot by TCP");
  app.add_option("--report", report_path, "write the JSON report here (else stdout)");
  std::vector<Robot> robots;
  std::vector<Cell> targets;
  try {
    app.parse(argc, argv);
    if (!realnet::is_dotted_quad(ip) || !realnet::is_dotted_quad(broadcast)) {
      throw CLI::ValidationError("--ip/--broadcast", "must be dotted IPv4 addresses");
    }
    for (const auto& s : robot_specs) robots.push_back(parse_robot(s));
    for (const auto& s : target_specs) targets.push_back(parse_cell(s, "--target"));
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    Host host(ip, broadcast, static_cast<std::uint16_t>(udp_port),
              static_cast<std::uint16_t>(tcp_port));
    host.robots = robots;
    host.targets = targets;
    std::string outcome = "arrived";
    bool ok = true;

    // 1. Learn the robots from their beacons, as AppController's UDP thread does.
    const bool heard = host.pump(after(discover_s), [&] { return host.all_heard(beacons); });
    const double heard_s = host.now_s();
    // 2. MAP by broadcast; 3. LOC and TAR to each robot by TCP; 4. BEGIN by broadcast.
    host.broadcast("MAP|" + std::to_string(rows) + "|" + std::to_string(cols));
    host.pump(after(gap_s), [] { return false; });
    for (const Robot& r : host.robots) {
      ok &= host.tcp(
          r, "LOC|" + std::to_string(r.start.row) + "|" + std::to_string(r.start.col) + "|" + r.dir,
          tcp_retry_s);
    }
    host.pump(after(gap_s), [] { return false; });
    // 3-5 once per round: TAR, BEGIN, watch the beacons until every robot that can stands on
    // a distinct target of the TAR (held for --settle); the next TAR leaves out what was reached.
    std::vector<Round> done_rounds;
    std::vector<Cell> open = targets;
    bool arrived = false;
    double begin_s = -1;
    while (!open.empty() && static_cast<int>(done_rounds.size()) < rounds) {
      host.new_round(open);
      Round round;
      round.targets = open;
      std::string tar = "TAR|" + std::to_string(open.size());
      for (const Cell& c : open) tar += "|" + std::to_string(c.row) + "|" + std::to_string(c.col);
      for (const Robot& r : host.robots) ok &= host.tcp(r, tar, tcp_retry_s);
      host.pump(after(gap_s), [] { return false; });
      host.broadcast("BEGIN");
      host.begun = true;
      round.begin_s = host.now_s();
      if (begin_s < 0) begin_s = round.begin_s;
      const auto deadline = after(timeout_s);
      arrived = false;
      while (!arrived && host.pump(deadline, [&] { return host.arrived(); })) {
        arrived = host.pump(after(settle_s), [&] { return !host.arrived(); }) == false;
      }
      round.end_s = host.now_s();
      round.arrived = arrived;
      round.reached = host.reached_cells();
      done_rounds.push_back(round);
      if (!arrived) break;
      std::vector<Cell> left;
      for (const Cell& c : open) {
        if (std::find(round.reached.begin(), round.reached.end(), c) == round.reached.end()) {
          left.push_back(c);
        }
      }
      open = left;
    }
    std::size_t reached_total = 0;
    for (const Round& r : done_rounds) reached_total += r.reached.size();
    if (!ok)
      outcome = "send-failed";
    else if (!arrived)
      outcome = "timeout";
    const double arrived_at_s = host.now_s();
    // 6. QUIT.
    if (quit) {
      host.broadcast("QUIT");
      if (quit_tcp) {
        for (const Robot& r : host.robots) host.tcp(r, "QUIT", 1.0);
      }
    }

    json report;
    report["host"] = ip;
    report["broadcast"] = broadcast;
    report["udp_port"] = udp_port;
    report["tcp_port"] = tcp_port;
    report["map"] = {{"rows", rows}, {"cols", cols}};
    report["targets"] = json::array();
    for (const Cell& c : targets) report["targets"].push_back(cell_json(c));
    report["all_heard"] = heard;
    report["heard_s"] = heard_s;
    report["begin_s"] = begin_s;
    report["end_s"] = arrived_at_s;
    report["arrived"] = arrived;
    report["targets_reached"] = reached_total;
    report["rounds"] = json::array();
    for (const Round& r : done_rounds) {
      json j = {{"begin_s", r.begin_s}, {"end_s", r.end_s}, {"arrived", r.arrived}};
      j["targets"] = json::array();
      for (const Cell& c : r.targets) j["targets"].push_back(cell_json(c));
      j["reached"] = json::array();
      for (const Cell& c : r.reached) j["reached"].push_back(cell_json(c));
      report["rounds"].push_back(j);
    }
    report["open_targets"] = json::array();
    for (const Cell& c : open) report["open_targets"].push_back(cell_json(c));
    report["outcome"] = outcome;
    report["robots"] = json::array();
    for (const Robot& r : host.robots) {
      json j = {{"ip", r.ip},
                {"sent_loc", cell_json(r.start)},
                {"sent_dir", r.dir},
                {"heard", r.heard},
                {"first_heard_s", r.first_heard_s},
                {"beacons", r.beacons},
                {"beacons_with_loc", r.beacons_with_loc},
                {"loc_after_begin", r.loc_after_begin},
                {"arrived_s", r.arrived_s}};
      j["last_loc"] = r.has_loc ? cell_json(r.last_loc) : json();
      j["last_dir"] = r.has_loc ? json(r.last_dir) : json();
      j["moved"] = r.has_loc && r.loc_after_begin && !(r.last_loc == r.start);
      report["robots"].push_back(j);
    }
    report["sent"] = host.sent;
    report["send_failures"] = host.failures;
    report["other_senders"] = host.other_senders;
    report["malformed_datagrams"] = host.malformed;
    report["control_from_others"] = host.control_heard;
    if (report_path.empty()) {
      std::cout << report.dump(2) << "\n";
    } else {
      std::ofstream out(report_path);
      out << report.dump(2) << "\n";
      if (!out) throw std::runtime_error("cannot write report " + report_path);
    }
    return outcome == "arrived" ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "thesis_host: " << e.what() << "\n";
    return 1;
  }
}

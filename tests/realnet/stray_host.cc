// stray_host: stray traffic for the real-network tests, over raw POSIX sockets (independent of
// the project's net library).
//
//   stray_host quit  --ip A --broadcast B --robot R [--robot R2 ...] [--spoof S]
//       CONTROL|<A or S>|STOP and ...|QUIT by broadcast and by TCP to every robot.
//   stray_host fuzz  --ip A --robot R [--broadcast B] --seed N --datagrams 1000 --tcp 1000
//       seeded random datagrams (to R, and to B if given) and one-shot TCP messages to R,
//       then the `where` check below.
//   stray_host where --ip A --robot R [--expect ROW,COL]
//       Q|A|WHERE by TCP to R; waits on A:tcp-port for R's Q|R|LOC|row|col|dir answer.
//
// Exit status: 0 when done (where: LOC answered, and as expected), 1 otherwise, 2 on bad usage.
// A JSON summary goes to stdout.
#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/rng.h"
#include "fuzz_messages.h"
#include "raw_wire.h"

namespace {

using nlohmann::json;
using realnet::Clock;

struct Options {
  std::string ip;                   // own address
  std::string broadcast;            // broadcast address ("" = none)
  std::vector<std::string> robots;  // robot addresses
  std::string spoof;                // field 1 to write instead of ip
  int udp_port = 8025;              // UDP port
  int tcp_port = 8100;              // TCP port
  std::uint64_t seed = 1;           // fuzz seed
  int datagrams = 1000;             // fuzz datagrams
  int tcp = 1000;                   // fuzz TCP messages
  std::string expect;               // "ROW,COL" the WHERE answer must carry
  double timeout_s = 10;            // WHERE answer timeout
};

int run_quit(const Options& o, json* out) {
  const std::string field1 = o.spoof.empty() ? o.ip : o.spoof;
  const auto sock = realnet::udp_socket(o.ip, 0);
  int tcp_ok = 0;
  for (const char* body : {"STOP", "QUIT"}) {
    const std::string msg = "CONTROL|" + field1 + "|" + body;
    if (!o.broadcast.empty()) {
      realnet::udp_send(sock, o.broadcast, static_cast<std::uint16_t>(o.udp_port), msg);
    }
    for (const std::string& r : o.robots) {
      tcp_ok += realnet::tcp_throw(o.ip, r, static_cast<std::uint16_t>(o.tcp_port), msg) ? 1 : 0;
    }
  }
  (*out)["tcp_delivered"] = tcp_ok;
  (*out)["field1"] = field1;
  return 0;
}

int run_where(const Options& o, json* out) {
  const realnet::Fd listener = realnet::tcp_listen(o.ip, static_cast<std::uint16_t>(o.tcp_port));
  json answers = json::array();
  int good = 0;
  for (const std::string& r : o.robots) {
    const std::string msg = "Q|" + o.ip + "|WHERE";
    const auto deadline = Clock::now() + std::chrono::seconds(2);
    const std::string error =
        realnet::tcp_send_once(o.ip, r, static_cast<std::uint16_t>(o.tcp_port), msg, deadline);
    json a = {{"robot", r}, {"error", error}};
    const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(o.timeout_s));
    while (error.empty() && Clock::now() < until) {
      std::string peer;
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
      const auto got = realnet::tcp_accept_read(listener, left, &peer);
      if (!got) break;
      const auto f = realnet::split_fields(realnet::c_string(*got));
      // Anything else the robot sends us (it may ask WHERE/WHAT back) is noted and skipped.
      if (f.size() == 6 && f[0] == "Q" && f[1] == r && f[2] == "LOC") {
        a["answer"] = std::string(realnet::c_string(*got));
        a["peer"] = peer;
        const std::string cell = f[3] + "," + f[4];
        a["matches"] = o.expect.empty() || o.expect == cell;
        if (a["matches"].get<bool>()) ++good;
        break;
      }
      a["other"].push_back(std::string(realnet::c_string(*got)));
    }
    answers.push_back(a);
  }
  (*out)["where"] = answers;
  return good == static_cast<int>(o.robots.size()) ? 0 : 1;
}

int run_fuzz(const Options& o, json* out) {
  garcia::Rng rng(o.seed);
  const auto sock = realnet::udp_socket(o.ip, 0);
  const std::string& robot = o.robots.front();
  json kinds = {{"random", 0}, {"oversized", 0}, {"lookalike", 0}, {"mutated", 0}};
  const char* names[] = {"random", "oversized", "lookalike", "mutated"};
  int udp_sent = 0, udp_failed = 0;
  for (int i = 0; i < o.datagrams; ++i) {
    realnet::FuzzKind kind;
    std::string m = realnet::fuzz_message(rng, o.ip, robot, &kind);
    if (m.size() > 65000) m.resize(65000);
    kinds[names[static_cast<int>(kind)]] = kinds[names[static_cast<int>(kind)]].get<int>() + 1;
    const std::string& to = (!o.broadcast.empty() && i % 2 == 1) ? o.broadcast : robot;
    try {
      realnet::udp_send(sock, to, static_cast<std::uint16_t>(o.udp_port), m);
      ++udp_sent;
    } catch (const std::runtime_error&) {
      ++udp_failed;  // e.g. EMSGSIZE; the kernel, not the robot, refused it
    }
  }
  int tcp_sent = 0, tcp_failed = 0;
  for (int i = 0; i < o.tcp; ++i) {
    realnet::FuzzKind kind;
    const std::string m = realnet::fuzz_message(rng, o.ip, robot, &kind);
    kinds[names[static_cast<int>(kind)]] = kinds[names[static_cast<int>(kind)]].get<int>() + 1;
    if (realnet::tcp_throw(o.ip, robot, static_cast<std::uint16_t>(o.tcp_port), m)) {
      ++tcp_sent;
    } else {
      ++tcp_failed;
    }
  }
  (*out)["udp_sent"] = udp_sent;
  (*out)["udp_failed"] = udp_failed;
  (*out)["tcp_sent"] = tcp_sent;
  (*out)["tcp_failed"] = tcp_failed;
  (*out)["kinds"] = kinds;
  return run_where(o, out);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"stray_host: stray traffic for the real-network tests"};
  app.require_subcommand(1);
  Options o;
  auto common = [&o](CLI::App* sub) {
    sub->add_option("--ip", o.ip, "own address")->required();
    sub->add_option("--robot", o.robots, "robot address (repeat)")->required();
    sub->add_option("--udp-port", o.udp_port)->check(CLI::Range(1, 65535));
    sub->add_option("--tcp-port", o.tcp_port)->check(CLI::Range(1, 65535));
    sub->add_option("--timeout", o.timeout_s, "s to wait for a WHERE answer");
    sub->add_option("--expect", o.expect, "ROW,COL the WHERE answer must carry");
  };
  CLI::App* quit = app.add_subcommand("quit", "STOP and QUIT from a stray host");
  common(quit);
  quit->add_option("--broadcast", o.broadcast, "also broadcast them here");
  quit->add_option("--spoof", o.spoof, "write this address as field 1");
  CLI::App* fuzz = app.add_subcommand("fuzz", "random datagrams and TCP messages, then WHERE");
  common(fuzz);
  fuzz->add_option("--broadcast", o.broadcast, "send every other datagram here");
  fuzz->add_option("--seed", o.seed, "RNG seed");
  fuzz->add_option("--datagrams", o.datagrams)->check(CLI::NonNegativeNumber);
  fuzz->add_option("--tcp", o.tcp)->check(CLI::NonNegativeNumber);
  CLI::App* where = app.add_subcommand("where", "ask WHERE and wait for the LOC answer");
  common(where);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  json out;
  int rc = 1;
  try {
    if (*quit) rc = run_quit(o, &out);
    if (*fuzz) rc = run_fuzz(o, &out);
    if (*where) rc = run_where(o, &out);
  } catch (const std::exception& e) {
    std::cerr << "stray_host: " << e.what() << "\n";
    out["error"] = e.what();
    rc = 1;
  }
  out["ok"] = rc == 0;
  std::cout << out.dump(2) << "\n";
  return rc;
}

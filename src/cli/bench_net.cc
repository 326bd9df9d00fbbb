// `arena bench net`: what control auth (net/auth.h) costs per message: bytes on the wire with
// and without the tag, and microseconds to sign and to verify (tag split, HMAC, replay window;
// the codec's parse, paid with or without auth, is timed apart). Messages of the default
// episode's kinds, plus a long PREF. Wall-clock medians over --reps batches.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include "cli/commands.h"
#include "net/address.h"
#include "net/auth.h"
#include "net/chunking.h"
#include "net/codec.h"

namespace garcia::cli {
namespace {

struct BenchNetOptions {
  int iterations = 2000;  // messages per batch
  int reps = 7;           // batches (median reported)
};

struct Sample {
  const char* name;
  net::Message message;
};

std::vector<Sample> samples() {
  net::ControlTar tar;
  tar.targets = {{1, 1}, {1, 6}, {8, 1}, {8, 6}};
  net::QueryPref pref4, pref40;
  for (int j = 0; j < 4; ++j)
    pref4.entries.push_back({0.25f * j + 1.37f, "t" + std::to_string(j), j});
  for (int j = 0; j < 40; ++j)
    pref40.entries.push_back({0.1f * j + 2.41f, "t" + std::to_string(j), j});
  return {{"CONTROL.BEGIN", {"127.0.0.2", net::ControlBegin{}}},
          {"CONTROL.TAR (4)", {"127.0.0.2", tar}},
          {"Q.LOC", {"127.0.0.10", net::QueryLoc{{3, 4}, net::Dir::kN}}},
          {"Q.PREF (4)", {"127.0.0.10", pref4}},
          {"Q.PREF (40)", {"127.0.0.10", pref40}},
          {"Q.BID", {"127.0.0.10", net::QueryBid{3, 2, 1.234567}}}};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Median over reps of the microseconds per call of f(i), i = 0..iterations-1.
template <typename F>
double per_call_us(const BenchNetOptions& o, F&& f) {
  std::vector<double> us;
  for (int r = 0; r < o.reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < o.iterations; ++i) f(i);
    const auto t1 = std::chrono::steady_clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / o.iterations);
  }
  return median(us);
}

void run_bench_net(const BenchNetOptions& o) {
  auto keys = std::make_shared<net::KeyRing>(net::parse_key_file(
      "k1 000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f\n", "bench"));
  const net::AuthConfig auth{net::AuthMode::kRequire, keys};
  const net::AuthChannel tcp{net::Transport::kTcp, 0x7f00000b};
  std::printf("control auth: HMAC-SHA256-128, libcrypto; %d messages x %d batches (median)\n",
              o.iterations, o.reps);
  std::printf("%-16s %8s %8s %8s %10s %10s %10s\n", "message", "bytes", "tagged", "+bytes",
              "sign us", "verify us", "parse us");
  for (const Sample& s : samples()) {
    const std::string plain = net::format_wire(s.message).front();
    net::Signer signer(auth, s.message.sender);
    const std::string tagged = signer.sign(plain, tcp);
    const double sign_us = per_call_us(o, [&](int) {
      volatile std::size_t n = signer.sign(plain, tcp).size();
      (void)n;
    });
    // Fresh counters for the verifier: every message must pass the window as a new one.
    std::vector<std::string> stream;
    for (int i = 0; i < o.iterations * o.reps; ++i) stream.push_back(signer.sign(plain, tcp));
    net::Verifier verifier(auth);
    const net::ParseResult parsed = net::parse_message(plain);
    const std::uint32_t sender = *net::parse_ipv4(s.message.sender);
    int next = 0, refused = 0;
    const double verify_us = per_call_us(o, [&](int) {
      const net::SplitMessage m = net::split_tag(stream[static_cast<std::size_t>(next++)]);
      if (!verifier.check(m, parsed.message, sender, tcp).accepted()) ++refused;
    });
    const double parse_us = per_call_us(o, [&](int) {
      volatile bool ok = net::parse_message(plain).ok();
      (void)ok;
    });
    std::printf("%-16s %8zu %8zu %8zu %10.2f %10.2f %10.2f%s\n", s.name, plain.size(),
                tagged.size(), tagged.size() - plain.size(), sign_us, verify_us, parse_us,
                refused ? "  (REFUSED some: a bug)" : "");
    if (refused) throw CommandError(1, "bench net: the verifier refused its own team's messages");
  }
  std::printf(
      "the episode's cost with and without a key: build/arena bench episode "
      "[--control-key FILE]\n");
}

}  // namespace

CLI::App* add_bench_net_command(CLI::App& bench) {
  auto o = std::make_shared<BenchNetOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "net", "Control auth per message: bytes with and without the tag, sign and verify time");
  cmd->add_option("--iterations", o->iterations, "messages per batch")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--reps", o->reps, "batches (median)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->callback([o] { run_bench_net(*o); });
  return cmd;
}

}  // namespace garcia::cli

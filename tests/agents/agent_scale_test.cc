// Teams too big for the thesis's 512-byte messages: AgentCores wired through an in-memory bus
// that carries every message as the endpoint does (net::format_wire: TARC / PREFC / XPREFC
// parts when the thesis form does not fit; each part parsed and dropped on its own; a
// Reassembler per receiver), with IdealBody bodies on the open 40 x 40 map. 10 x 45, 100 x 100
// and 200 x 200 must decide with validity and agreement; lost parts must be made good by the
// existing repeats (WHAT, the host's re-sent TAR). No sockets, no physics: the full-physics
// figures are in README ("Benchmarks").
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <set>

#include "agents/agent_core.h"
#include "alloc/cost_matrix.h"
#include "core/rng.h"
#include "ideal_body.h"
#include "in_memory_team.h"
#include "net/chunking.h"

namespace garcia::agents {
namespace {

using testing::IdealBody;

constexpr SimNanos kTick = 10'000'000;  // 10 ms
const char* kHost = "127.0.0.2";
constexpr int kSide = 40;  // open-40x40

std::string addr(int i) {
  return "127.0.0." + std::to_string(10 + i);
}

struct Bus {
  alloc::AllocatorRegistry registry;
  std::vector<std::unique_ptr<IdealBody>> bodies;
  std::vector<std::unique_ptr<AgentCore>> cores;
  std::map<std::string, net::Reassembler> reassembly;  // one per receiver, as in its endpoint
  testing::Inbox inbox;
  // Whether to lose one part (or whole message) from -> to; null: nothing is lost.
  std::function<bool(const std::string& from, const std::string& to, const net::Message&)> lose;
  std::uint64_t parts_sent = 0, lost = 0, lost_parts = 0, lost_tar_parts = 0, reassembled = 0;
  SimNanos now = 0;

  void add(int n, const std::string& allocator = "column-decided") {
    for (int i = 0; i < n; ++i) {
      AgentConfig cfg;
      cfg.address = addr(i);
      cfg.name = "r" + std::to_string(i);
      cfg.allocator = allocator;
      cfg.grid.rows = kSide;
      cfg.grid.cols = kSide;
      cfg.beacon_min_s = 5;
      cfg.beacon_max_s = 20;
      cfg.expected_robots = n;
      bodies.push_back(std::make_unique<IdealBody>(cfg.name));
      cores.push_back(std::make_unique<AgentCore>(cfg, registry, *bodies.back(),
                                                  Rng(77 + static_cast<std::uint64_t>(i))));
      cores.back()->start(now);
    }
  }
  // One message from -> to as the wire carries it: parts, each parsed, maybe lost, reassembled.
  void carry(const net::Message& m, const std::string& to, net::Transport via) {
    const std::vector<std::string> pieces = net::format_wire(m);
    for (const std::string& p : pieces) {
      ASSERT_LE(p.size(), net::kMaxMessageBytes);
      net::ParseResult r = net::parse_message(p);
      ASSERT_TRUE(r.ok()) << r.reason << ": " << p.substr(0, 80);
      if (lose && lose(m.sender, to, r.message)) {
        ++lost;
        lost_parts += net::is_part(r.message.body) ? 1 : 0;
        lost_tar_parts += std::holds_alternative<net::ControlTarPart>(r.message.body) ? 1 : 0;
        continue;
      }
      if (!net::is_part(r.message.body)) {
        inbox[to].push_back({r.message, via});
        continue;
      }
      ++parts_sent;
      net::Reassembler::Outcome o = reassembly[to].add(r.message);
      if (o.whole) {
        ++reassembled;
        inbox[to].push_back({*o.whole, via});
      }
    }
  }
  void route(const Outgoing& o) {
    if (o.via == net::Transport::kUdp) {
      for (auto& c : cores) {
        if (c->config().address != o.message.sender) carry(o.message, c->config().address, o.via);
      }
    } else if (o.to != kHost) {
      carry(o.message, o.to, o.via);
    }
  }
  void host_tcp_all(const net::Body& body) {
    for (auto& c : cores)
      carry(net::Message{kHost, body}, c->config().address, net::Transport::kTcp);
  }
  // The host's script: MAP, LOC to each, the TAR to each, BEGIN (again: a re-send).
  void setup(const std::vector<net::Cell>& targets) {
    host_tcp_all(net::ControlMap{kSide, kSide});
    for (std::size_t i = 0; i < cores.size(); ++i) {
      const int k = static_cast<int>(i);
      carry(net::Message{kHost, net::ControlLoc{{k / kSide, k % kSide}, net::Dir::kN}},
            cores[i]->config().address, net::Transport::kTcp);
    }
    host_tcp_all(net::ControlTar{targets});
    host_tcp_all(net::ControlBegin{});
  }
  void tick() {
    now += kTick;
    testing::deliver_tick(cores, bodies, inbox, now);
    for (auto& c : cores) {
      for (auto& o : c->take_outbox()) route(o);
    }
  }
  bool all_done() const {
    return std::all_of(cores.begin(), cores.end(), [](const auto& c) {
      return !c->result().decisions.empty() && c->phase() == AgentPhase::kIdle;
    });
  }
  bool run(double seconds, const std::function<void()>& each_second = nullptr) {
    const SimNanos end = now + from_seconds(seconds);
    while (now < end) {
      tick();
      if (each_second && now % kNanosPerSecond == 0) each_second();
      if (all_done()) return true;
    }
    return false;
  }
};

// Targets on the far rows, robots on the near ones: every cell distinct.
std::vector<net::Cell> targets_of(int m) {
  std::vector<net::Cell> t;
  for (int j = 0; j < m; ++j) t.push_back({kSide - 1 - j / kSide, (j * 7) % kSide});
  return t;
}

// Every robot decided on the same matrix and assignment, valid, and drove to its own target.
void expect_valid_agreement(Bus& b, int n, int m) {
  ASSERT_EQ(static_cast<int>(b.cores.size()), n);
  const DecisionRecord& first = b.cores[0]->result().decisions.at(0);
  ASSERT_EQ(static_cast<int>(first.robots.size()), n);
  EXPECT_TRUE(alloc::is_valid(first.assignment, n, m))
      << alloc::validity_problem(first.assignment, n, m);
  std::set<int> taken;
  for (auto& c : b.cores) {
    const DecisionRecord& d = c->result().decisions.at(0);
    EXPECT_EQ(d.targets.size(), static_cast<std::size_t>(m)) << c->config().address;
    EXPECT_TRUE(d.excluded.empty()) << c->config().address << " left out " << d.excluded[0].address;
    EXPECT_EQ(d.robots, first.robots);
    EXPECT_EQ(d.assignment, first.assignment) << c->config().address;
    if (d.own_target >= 0) {
      EXPECT_EQ(d.outcome, "arrived") << c->config().address << ": " << d.detail;
      EXPECT_TRUE(taken.insert(d.own_target).second);
    }
  }
  EXPECT_EQ(static_cast<int>(taken.size()), std::min(n, m));
}

void decide(int n, int m, double max_s) {
  Bus b;
  b.add(n);
  const std::vector<net::Cell> targets = targets_of(m);
  b.setup(targets);
  ASSERT_TRUE(b.run(max_s)) << n << " x " << m << " did not decide in " << max_s << " s";
  EXPECT_GT(b.reassembled, 0u) << "the TAR and PREFs of this team do not fit one message";
  expect_valid_agreement(b, n, m);
  EXPECT_EQ(b.cores[0]->result().decisions.at(0).costs.front().size(), static_cast<size_t>(m));
}

TEST(AgentScale, TenRobotsFortyFiveTargetsDecide) {
  decide(10, 45, 60);
}
TEST(AgentScale, HundredByHundredDecides) {
  decide(100, 100, 120);
}
TEST(AgentScale, TwoHundredByTwoHundredDecides) {
  decide(200, 200, 200);
}

// The first PREFC part 1 from robot 0 to robot 1 is lost: robot 1 asks WHAT again, the answer
// is the whole PREF again, and the held parts plus the re-sent one reassemble.
TEST(AgentScale, ALostPrefPartIsRecoveredByWhat) {
  Bus b;
  b.add(10);
  bool lost_once = false;
  b.lose = [&](const std::string& from, const std::string& to, const net::Message& m) {
    const auto* p = std::get_if<net::QueryPrefPart>(&m.body);
    if (lost_once || !p || from != addr(0) || to != addr(1) || p->part != 1) return false;
    lost_once = true;
    return true;
  };
  b.setup(targets_of(60));
  ASSERT_TRUE(b.run(60));
  EXPECT_TRUE(lost_once);
  expect_valid_agreement(b, 10, 60);
}

// 15% of every message and part lost, the TAR included; the host re-sends its setup every
// second for 10 s (as HostScript::resend_for_s does under loss).
TEST(AgentScale, RandomLossOfPartsIsRecovered) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Bus b;
    b.add(12);
    std::uint64_t k = 0;
    b.lose = [&](const std::string&, const std::string&, const net::Message&) {
      return hash_draw({seed, k++}) < 0.15;
    };
    const std::vector<net::Cell> targets = targets_of(120);  // TAR and PREF in parts
    b.setup(targets);
    int resends = 0;
    const bool done = b.run(120, [&] {
      if (resends++ < 10) b.setup(targets);
    });
    for (auto& c : b.cores) {
      EXPECT_FALSE(c->result().decisions.empty())
          << "seed " << seed << ": " << c->config().address << " still " << phase_name(c->phase());
    }
    ASSERT_TRUE(done) << "seed " << seed;
    EXPECT_GT(b.lost_parts, 0u);
    EXPECT_GT(b.lost_tar_parts, 0u);
    expect_valid_agreement(b, 12, 120);
  }
}

// A distributed allocator's XPREF of 45 values goes as XPREFC parts every round.
TEST(AgentScale, ChunkedXprefRoundsDecide) {
  Bus b;
  b.add(6, "coupled-selection");
  b.setup(targets_of(45));
  ASSERT_TRUE(b.run(120));
  expect_valid_agreement(b, 6, 45);
  EXPECT_GT(b.cores[0]->result().decisions.at(0).rounds, 0);
}

}  // namespace
}  // namespace garcia::agents

// Net layer speed: codec throughput, one-shot TCP on loopback, and the wall time of one
// all-to-all PREF exchange among 10, 50 and 100 endpoints (one thread each, as the agents
// run). Loopback only; ports 21000-21099. Targets: parse+format > 1M msg/s on one core;
// 100-endpoint exchange < 1 s.
#include <benchmark/benchmark.h>
#include <poll.h>

#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "net/codec.h"
#include "net/endpoint.h"

namespace garcia::net {
namespace {

std::vector<Message> mixed_messages() {
  QueryPref pref;
  for (int j = 0; j < 8; ++j) {
    pref.entries.push_back({0.1f * static_cast<float>(j) + 0.0123f, "t" + std::to_string(j), j});
  }
  return {
      {"127.0.0.10", Beacon{ControlLoc{{3, 4}, Dir::kNE}}},
      {"127.0.0.11", pref},
      {"127.0.0.12", QueryLoc{{9, 1}, Dir::kS}},
      {"127.0.0.2", ControlMap{20, 30}},
      {"127.0.0.13", QueryWhere{}},
      {"127.0.0.2", ControlTar{{{1, 2}, {3, 4}, {5, 6}, {7, 8}}}},
      {"127.0.0.14", QueryBid{3, 2, 0.75}},
  };
}

void BM_FormatParse(benchmark::State& state) {
  std::vector<Message> msgs = mixed_messages();
  std::size_t i = 0, bytes = 0;
  for (auto _ : state) {
    std::string s = format_message(msgs[i]);
    ParseResult r = parse_message(s);
    benchmark::DoNotOptimize(r);
    bytes += s.size();
    i = (i + 1) % msgs.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}
BENCHMARK(BM_FormatParse);

void BM_Parse(benchmark::State& state) {
  std::vector<std::string> wire;
  for (const Message& m : mixed_messages()) wire.push_back(format_message(m));
  std::size_t i = 0;
  for (auto _ : state) {
    ParseResult r = parse_message(wire[i]);
    benchmark::DoNotOptimize(r);
    i = (i + 1) % wire.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Parse);

void BM_Format(benchmark::State& state) {
  std::vector<Message> msgs = mixed_messages();
  std::size_t i = 0;
  for (auto _ : state) {
    std::string s = format_message(msgs[i]);
    benchmark::DoNotOptimize(s);
    i = (i + 1) % msgs.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Format);

EndpointConfig config(int i, std::uint16_t udp, std::uint16_t tcp, bool open_udp) {
  EndpointConfig c;
  c.address = loopback_robot_address(i);
  c.udp_port = udp;
  c.tcp_port = tcp;
  c.open_udp = open_udp;
  return c;
}

// Wait on one endpoint's fd and drain it until `want` messages arrived.
std::size_t receive(Endpoint& e, std::size_t want) {
  std::size_t got = 0;
  pollfd p{e.poll_fd(), POLLIN, 0};
  while (got < want) {
    if (::poll(&p, 1, 2000) <= 0) break;
    got += e.drain(0).size();
  }
  return got;
}

void BM_TcpOneShot(benchmark::State& state) {
  Endpoint a(config(0, 21000, 21001, false)), b(config(1, 21000, 21001, false));
  for (auto _ : state) {
    if (!a.send_tcp("127.0.0.11", QueryWhere{}).ok || receive(b, 1) != 1) {
      state.SkipWithError("one-shot TCP message lost");
      break;
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TcpOneShot)->UseRealTime();

// One all-to-all PREF exchange: every endpoint's thread sends its PREF to each other endpoint
// and reads the n-1 it is sent. Timed from the start signal until every thread has all.
void BM_AllToAllPref(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<std::unique_ptr<Endpoint>> eps;
  for (int i = 0; i < n; ++i)
    eps.push_back(std::make_unique<Endpoint>(config(i, 21010, 21011, false)));
  QueryPref pref;
  for (int j = 0; j < n; ++j)
    pref.entries.push_back(
        {0.123456f * static_cast<float>(j % 7), "t" + std::to_string(j % 30), j % 30});
  pref.entries.resize(std::min<std::size_t>(pref.entries.size(), 8));
  for (std::size_t j = 0; j < pref.entries.size(); ++j) {
    pref.entries[j].key = "t" + std::to_string(j);
    pref.entries[j].target = static_cast<int>(j);
  }
  std::uint64_t lost = 0;
  for (auto _ : state) {
    std::atomic<bool> go{false};
    std::atomic<std::uint64_t> missing{0};
    std::vector<std::thread> threads;
    for (int i = 0; i < n; ++i) {
      threads.emplace_back([&, i] {
        while (!go.load(std::memory_order_acquire)) std::this_thread::yield();
        Endpoint& me = *eps[static_cast<std::size_t>(i)];
        for (int j = 0; j < n; ++j) {
          if (j != i) me.send_tcp(loopback_robot_address(j), pref);
        }
        missing += static_cast<std::uint64_t>(n - 1) - receive(me, static_cast<std::size_t>(n - 1));
      });
    }
    auto t0 = std::chrono::steady_clock::now();
    go.store(true, std::memory_order_release);
    for (auto& t : threads) t.join();
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    lost += missing.load();
  }
  if (lost > 0) state.SkipWithError("PREF messages lost");
  state.counters["messages"] = static_cast<double>(n) * (n - 1);
}
BENCHMARK(BM_AllToAllPref)
    ->Arg(10)
    ->Arg(50)
    ->Arg(100)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace garcia::net

BENCHMARK_MAIN();

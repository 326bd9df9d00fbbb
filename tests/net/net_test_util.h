// Helpers shared by the net tests: loopback endpoints on test ports and a poll-until loop.
#pragma once

#include <poll.h>

#include <chrono>
#include <functional>
#include <memory>
#include <vector>

#include "net/endpoint.h"

namespace garcia::net::testing {

// An endpoint config for robot i of a loopback team on the given test ports.
inline EndpointConfig loopback_config(int i, std::uint16_t udp_port, std::uint16_t tcp_port) {
  EndpointConfig c;
  c.address = loopback_robot_address(i);
  c.udp_port = udp_port;
  c.tcp_port = tcp_port;
  return c;
}

// Poll the endpoints' fds and call `on_ready(i)` for each readable one until `done()` or the
// wall-clock timeout. Returns done().
inline bool poll_until(const std::vector<Endpoint*>& eps, const std::function<void(int)>& on_ready,
                       const std::function<bool()>& done,
                       std::chrono::milliseconds timeout = std::chrono::milliseconds(10000)) {
  auto end = std::chrono::steady_clock::now() + timeout;
  std::vector<pollfd> fds;
  for (Endpoint* e : eps) fds.push_back({e->poll_fd(), POLLIN, 0});
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    for (auto& p : fds) p.revents = 0;
    int n = ::poll(fds.data(), fds.size(), 50);
    if (n <= 0) continue;
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].revents & POLLIN) on_ready(static_cast<int>(i));
    }
  }
  return true;
}

}  // namespace garcia::net::testing

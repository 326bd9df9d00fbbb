// The registry of endpoints living in this process, shared by all of them. It decides which
// messages are counted in flight for the lockstep clock: a sender counts a message once per
// in-process receiver that will get a copy; a receiver marks handled what an in-process
// sender sent. All endpoints of one directory use its gate. Thread-safe.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <utility>

#include "core/lockstep_gate.h"

namespace garcia::net {

class InProcessDirectory {
 public:
  explicit InProcessDirectory(LockstepGate* gate = nullptr) : gate_(gate) {}  // null: no counting
  LockstepGate* gate() const { return gate_; }  // the clock gate messages are counted at

  // Register an endpoint (address host order). udp_port / tcp_port 0 = that socket not open.
  void add(std::uint32_t address, std::uint16_t udp_port, std::uint16_t tcp_port);
  void remove(std::uint32_t address, std::uint16_t udp_port, std::uint16_t tcp_port);  // undo add

  int udp_receivers(std::uint16_t udp_port) const;  // endpoints with a UDP socket on that port
  bool has_tcp(std::uint32_t address, std::uint16_t tcp_port) const;  // a server there, in-process
  // The address belongs (or belonged) to an in-process endpoint: what it sends was counted.
  bool is_in_process_sender(std::uint32_t address) const;

 private:
  LockstepGate* gate_;
  mutable std::mutex mutex_;
  std::map<std::uint16_t, int> udp_;                       // port -> number of sockets
  std::set<std::pair<std::uint32_t, std::uint16_t>> tcp_;  // (address, port) of servers
  std::set<std::uint32_t> senders_;                        // every address ever added
};

}  // namespace garcia::net

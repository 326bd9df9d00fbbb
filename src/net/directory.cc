#include "net/directory.h"

namespace garcia::net {

void InProcessDirectory::add(std::uint32_t address, std::uint16_t udp_port,
                             std::uint16_t tcp_port) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (udp_port != 0) ++udp_[udp_port];
  if (tcp_port != 0) tcp_.insert({address, tcp_port});
  senders_.insert(address);
}

void InProcessDirectory::remove(std::uint32_t address, std::uint16_t udp_port,
                                std::uint16_t tcp_port) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (udp_port != 0) {
    auto it = udp_.find(udp_port);
    if (it != udp_.end() && --it->second <= 0) udp_.erase(it);
  }
  if (tcp_port != 0) tcp_.erase({address, tcp_port});
}

int InProcessDirectory::udp_receivers(std::uint16_t udp_port) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = udp_.find(udp_port);
  return it == udp_.end() ? 0 : it->second;
}

bool InProcessDirectory::has_tcp(std::uint32_t address, std::uint16_t tcp_port) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return tcp_.count({address, tcp_port}) > 0;
}

bool InProcessDirectory::is_in_process_sender(std::uint32_t address) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return senders_.count(address) > 0;
}

}  // namespace garcia::net

#include "net/address.h"

#include <stdexcept>

namespace garcia::net {

std::string loopback_robot_address(int i) {
  if (i < 0 || i >= kMaxLoopbackRobots) {
    throw std::invalid_argument("robot index " + std::to_string(i) +
                                " does not fit the loopback layout 127.0.0.(10+i): use 0.." +
                                std::to_string(kMaxLoopbackRobots - 1));
  }
  return "127.0.0." + std::to_string(10 + i);
}

}  // namespace garcia::net

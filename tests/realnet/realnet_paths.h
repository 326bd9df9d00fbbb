// Where the real-network tests find the programs they start and put their logs.
#pragma once

#include <string>

namespace realnet {

inline std::string thesis_host_bin() {
  return REALNET_THESIS_HOST;
}  // tests/realnet/thesis_host
inline std::string stray_host_bin() {
  return REALNET_STRAY_HOST;
}  // tests/realnet/stray_host
inline std::string arena_bin() {
  return REALNET_ARENA;
}  // the arena executable
// Per-test log directory under the build tree: <build>/tests/realnet/logs/<tag>; the NetnsLab
// given it empties it, so it holds one run's logs and results only (NetnsLab::log_dir()).
inline std::string lab_log_dir(const std::string& tag) {
  return std::string(REALNET_LOG_ROOT) + "/" + tag;
}

}  // namespace realnet

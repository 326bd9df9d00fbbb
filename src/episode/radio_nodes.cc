#include "episode/radio_nodes.h"

#include <mutex>
#include <stdexcept>

#include "core/rng.h"
#include "net/address.h"

namespace garcia::episode {
namespace {

constexpr std::uint64_t kRadioTag = 0x726164696fULL;  // "radio"

std::uint32_t address_of(const std::string& text) {
  const std::optional<std::uint32_t> a = net::parse_ipv4(text);
  if (!a) throw std::invalid_argument("radio: '" + text + "' is not a dotted IPv4 address");
  return *a;
}

}  // namespace

RadioNodes::RadioNodes(const std::vector<std::string>& robot_addresses,
                       const std::string& host_address, net::RadioPoint host_at)
    : host_(host_at), robots_(robot_addresses.size()) {
  for (std::size_t i = 0; i < robot_addresses.size(); ++i) {
    index_[address_of(robot_addresses[i])] = static_cast<int>(i);
  }
  if (!host_address.empty()) index_[address_of(host_address)] = -1;
}

void RadioNodes::update(const World& w) {
  std::unique_lock lock(mutex_);
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const Pose2 p = w.true_pose(static_cast<int>(i));
    robots_[i] = {p.x, p.y};
  }
}

std::optional<net::RadioPoint> RadioNodes::position(std::uint32_t address) const {
  const auto it = index_.find(address);
  if (it == index_.end()) return std::nullopt;
  if (it->second < 0) return host_;
  std::shared_lock lock(mutex_);
  return robots_[static_cast<std::size_t>(it->second)];
}

namespace {
constexpr double kHostEdgeInset_m = 0.05;  // the default host point's distance inside the edge
}  // namespace

net::RadioPoint host_radio_point(const Scenario& s, const maps::GridSpec& g) {
  if (s.radio.host_cell) {
    const maps::Point2 c = g.cell_center(s.radio.host_cell->row, s.radio.host_cell->col);
    return {c.x, c.y};
  }
  // On the south edge, 5 cm inside it: exactly on the edge, the sight line of every host link
  // grazed the south wall's inner face, and with walls on no robot heard the host.
  return {g.origin_x + g.width() / 2, g.origin_y - g.height() + kHostEdgeInset_m};
}

std::unique_ptr<EpisodeRadio> make_episode_radio(const Scenario& s, const World& world,
                                                 const std::vector<std::string>& robot_addresses,
                                                 const std::string& host_address) {
  net::RadioConfig config = s.radio.config;
  config.seed = hash_tuple({s.seed, kRadioTag});
  if (const auto host = net::parse_ipv4(host_address)) config.host = *host;
  auto out = std::make_unique<EpisodeRadio>();
  out->nodes = std::make_unique<RadioNodes>(robot_addresses, host_address,
                                            host_radio_point(s, world.grid()));
  if (config.walls) {
    const double z = world.grid().surface_z + config.antenna_height_m;
    out->sight = std::make_unique<WallSight>(world.model(), world.data(), z);
  }
  out->radio = std::make_unique<net::Radio>(config, out->nodes.get(), out->sight.get());
  if (!out->radio->active()) return nullptr;  // perfect: loopback as it is
  out->nodes->update(world);
  return out;
}

}  // namespace garcia::episode

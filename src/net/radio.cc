#include "net/radio.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/rng.h"

namespace garcia::net {
namespace {

// Distinct streams per purpose, so a fading draw and a drop draw are independent.
enum Purpose : std::uint64_t { kShadowA = 1, kShadowB = 2, kError = 3, kDrop = 4 };

}  // namespace

const char* radio_loss_name(RadioLoss l) {
  switch (l) {
    case RadioLoss::kNone:
      return "";
    case RadioLoss::kOutOfRange:
      return "out of range";
    case RadioLoss::kBlocked:
      return "blocked by wall";
    case RadioLoss::kFaded:
      return "faded";
    case RadioLoss::kOverCapacity:
      return "over capacity";
  }
  return "";
}

Radio::Radio(RadioConfig config, const PositionSource* positions, const SightLine* sight)
    : config_(config), positions_(positions), sight_(sight) {
  check_radio_config(config_);
  active_ = radio_active(config_);
  if (active_ && positions_ == nullptr) {
    throw std::invalid_argument("radio: a radio model other than perfect needs node positions");
  }
  if (config_.walls && sight_ == nullptr) {
    throw std::invalid_argument("radio: walls: true needs the arena's static geometry");
  }
}

bool Radio::simulated(std::uint32_t address) const {
  return positions_ != nullptr && positions_->position(address).has_value();
}

RadioLoss Radio::link(std::uint32_t from, std::uint32_t to, Transport t, std::uint64_t seq,
                      std::size_t bytes) const {
  if (!active_) return RadioLoss::kNone;
  const std::optional<RadioPoint> a = positions_->position(from);
  const std::optional<RadioPoint> b = positions_->position(to);
  if (!a || !b) return RadioLoss::kNone;  // a real radio outside the process
  const double d = std::hypot(b->x - a->x, b->y - a->y);
  const bool host_link = config_.host != 0 && (from == config_.host || to == config_.host);
  const double range =
      host_link && config_.host_range_m > 0 ? config_.host_range_m : config_.range_m;
  const bool ranged = config_.model != RadioModel::kPerfect && range > 0;
  if (ranged && d > range) return RadioLoss::kOutOfRange;
  if (config_.walls && sight_->blocked(*a, *b)) return RadioLoss::kBlocked;
  const std::uint64_t tr = t == Transport::kUdp ? 0 : 1;
  auto draw = [&](Purpose p) { return hash_draw({config_.seed, p, from, to, tr, seq}); };
  if (config_.model == RadioModel::kLogDistance) {
    double rx = mean_received_dbm(config_, d);
    if (config_.sigma_db > 0) {  // Box-Muller: one standard normal from two uniform draws
      const double u1 = 1.0 - draw(kShadowA);  // (0, 1]
      const double u2 = draw(kShadowB);
      rx += config_.sigma_db * std::sqrt(-2.0 * std::log(u1)) *
            std::cos(2.0 * std::numbers::pi * u2);
    }
    if (draw(kError) < packet_error_rate(config_, rx, bytes)) return RadioLoss::kFaded;
  }
  if (config_.drop_prob > 0 && draw(kDrop) < config_.drop_prob) return RadioLoss::kFaded;
  return RadioLoss::kNone;
}

bool RadioWindow::admit(SimNanos now, std::size_t bytes, double capacity_bps) {
  if (!(capacity_bps > 0)) return true;
  const SimNanos window = from_seconds(1.0);
  while (!sent_.empty() && sent_.front().first <= now - window) {
    bytes_ -= sent_.front().second;
    sent_.pop_front();
  }
  if (static_cast<double>(bytes_ + bytes) * 8.0 > capacity_bps) return false;
  sent_.emplace_back(now, bytes);
  bytes_ += bytes;
  return true;
}

}  // namespace garcia::net

#include "net/radio_model.h"

#include <cmath>
#include <stdexcept>

namespace garcia::net {
namespace {

void check_finite(double v, const char* field, bool positive = false) {
  if (!std::isfinite(v) || (positive && !(v > 0))) {
    throw std::invalid_argument(std::string("radio: ") + field + " must be a finite number" +
                                (positive ? " > 0" : ""));
  }
}

void check_non_negative(double v, const char* field) {
  if (!std::isfinite(v) || v < 0) {
    throw std::invalid_argument(std::string("radio: ") + field + " must be >= 0 (finite)");
  }
}

double dbm_to_mw(double dbm) {
  return std::pow(10.0, dbm / 10.0);
}

}  // namespace

const char* radio_model_name(RadioModel m) {
  switch (m) {
    case RadioModel::kPerfect:
      return "perfect";
    case RadioModel::kDisc:
      return "disc";
    case RadioModel::kLogDistance:
      return "log-distance";
  }
  return "perfect";
}

std::optional<RadioModel> parse_radio_model(const std::string& s) {
  if (s == "perfect") return RadioModel::kPerfect;
  if (s == "disc") return RadioModel::kDisc;
  if (s == "log-distance") return RadioModel::kLogDistance;
  return std::nullopt;
}

std::optional<RadioConfig> radio_preset(const std::string& name) {
  RadioConfig c;
  if (name == "wifi") {  // gz-sim RFComms' defaults: its RangeConfiguration and RadioConfiguration
    c.model = RadioModel::kLogDistance;
    c.range_m = 50;
    c.exponent = 2.5;
    c.l0_db = 40;
    c.sigma_db = std::sqrt(10.0);  // RFComms keeps sigma = 10 as the variance of its normal
    c.tx_power_dbm = 27;
    c.noise_floor_dbm = -90;
    c.capacity_bps = 54e6;
    c.per_byte = true;
    c.walls = false;
    return c;
  }
  if (name == "range-and-bearing") {  // ARGoS foot-bot range_and_bearing: rab_range, occlusion
    c.model = RadioModel::kDisc;
    c.range_m = 3;
    c.walls = true;
    c.drop_prob = 0;  // ARGoS's packet_drop_prob default
    return c;
  }
  return std::nullopt;
}

const char* radio_preset_names() {
  return "wifi, range-and-bearing";
}

void check_radio_config(const RadioConfig& c) {
  check_non_negative(c.range_m, "range_m");
  check_non_negative(c.host_range_m, "host_range_m");
  if (!(c.drop_prob >= 0 && c.drop_prob <= 1)) {
    throw std::invalid_argument("radio: drop_prob must be a probability in [0, 1]");
  }
  check_non_negative(c.antenna_height_m, "antenna_height_m");
  check_non_negative(c.capacity_bps, "capacity_bps");
  check_finite(c.tx_power_dbm, "tx_power_dbm");
  check_finite(c.l0_db, "l0_db");
  check_finite(c.d0_m, "d0_m", true);
  check_finite(c.exponent, "exponent", true);
  check_non_negative(c.sigma_db, "sigma_db");
  check_finite(c.noise_floor_dbm, "noise_floor_dbm");
  if (c.model == RadioModel::kDisc && !(c.range_m > 0)) {
    throw std::invalid_argument(
        "radio: the disc model needs range_m > 0 (metres; e.g. \"range_m\": 3 or --radio-range 3)");
  }
}

bool radio_active(const RadioConfig& c) {
  return c.model != RadioModel::kPerfect || c.walls || c.drop_prob > 0 || c.capacity_bps > 0;
}

double mean_received_dbm(const RadioConfig& c, double distance_m) {
  const double d = std::max(distance_m, c.d0_m);
  return c.tx_power_dbm - (c.l0_db + 10.0 * c.exponent * std::log10(d / c.d0_m));
}

double bit_error_rate(const RadioConfig& c, double rx_dbm) {
  return std::erfc(std::sqrt(dbm_to_mw(rx_dbm) / dbm_to_mw(c.noise_floor_dbm)));
}

double packet_error_rate(const RadioConfig& c, double rx_dbm, std::size_t bytes) {
  const double ber = bit_error_rate(c, rx_dbm);
  if (ber >= 1) return 1;
  const double units = static_cast<double>(bytes) * (c.per_byte ? 1.0 : 8.0);
  return 1.0 - std::exp(units * std::log1p(-ber));
}

}  // namespace garcia::net

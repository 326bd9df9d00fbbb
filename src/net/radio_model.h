// The radio's link models as plain formulas, without sockets or positions (docs/radio.md):
//  - perfect: every message is delivered (loopback as it is; the default);
//  - disc: delivered within range_m, never beyond;
//  - log-distance: received power P = tx_power - (l0 + 10 n log10(d / d0)) + X, X ~ N(0, sigma)
//    shadowing (log-normal in mW), beyond max_range nothing; bit error rate of QPSK from the
//    signal-to-noise ratio, BER = erfc(sqrt(P_mW / N_mW)); packet error 1 - (1 - BER)^units
//    with units the message's bytes (per_byte, as gz-sim RFComms) or bits.
// Presets reproduce other simulators' defaults, named after the radio they model:
//  - "wifi": gz-sim RFComms (54 Mb/s 802.11g-like radio, log-distance, no occlusion);
//  - "range-and-bearing": ARGoS foot-bot infrared range-and-bearing (3 m disc, occluded).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace garcia::net {

enum class RadioModel { kPerfect, kDisc, kLogDistance };
const char* radio_model_name(RadioModel m);                        // "perfect", "disc", ...
std::optional<RadioModel> parse_radio_model(const std::string& s);  // the reverse

struct RadioConfig {
  RadioModel model = RadioModel::kPerfect;  // which link model
  double range_m = 0;            // disc: delivered within this; log-distance: max range (0: none)
  double drop_prob = 0;          // extra loss of every in-range message, [0, 1] (ARGoS's
                                 // packet_drop_prob), drawn as "faded"
  bool walls = false;            // a link crossing a wall or obstacle geom is blocked
  double antenna_height_m = 0.1; // walls: the sight line runs this high above the map surface
  double capacity_bps = 0;       // a node's transmit capacity per 1 s window (0: unlimited)
  // log-distance parameters (defaults: gz-sim RFComms'):
  double tx_power_dbm = 27;      // transmit power
  double l0_db = 40;             // path loss at the reference distance d0
  double d0_m = 1;               // reference distance (closer links count as d0)
  double exponent = 2.5;         // path-loss (fading) exponent n
  double sigma_db = 3.1623;      // shadowing standard deviation (gz's sigma 10 is a variance)
  double noise_floor_dbm = -90;  // receiver noise floor
  bool per_byte = true;          // packet error counts BER per byte (gz) instead of per bit
  double host_range_m = 0;       // links to and from the host reach this far (0: range_m), e.g.
                                 // a base station's mast over the robots' small radios
  std::uint32_t host = 0;        // the host's address (host order; set by the episode, 0: none)
  std::uint64_t seed = 1;        // the run's radio seed (every draw derives from it)
  friend bool operator==(const RadioConfig&, const RadioConfig&) = default;  // every field
};

// The preset's configuration ("wifi", "range-and-bearing"), or nullopt for an unknown name.
std::optional<RadioConfig> radio_preset(const std::string& name);
const char* radio_preset_names();  // "wifi, range-and-bearing", for messages

// Throws std::invalid_argument naming the bad field (negative range, probability outside
// [0, 1], a disc without a range, non-finite numbers...).
void check_radio_config(const RadioConfig& c);
// Can this configuration lose anything (a model other than perfect, walls, drops, capacity)?
bool radio_active(const RadioConfig& c);

// log-distance, the mean (unshadowed) received power at distance d, dBm.
double mean_received_dbm(const RadioConfig& c, double distance_m);
// QPSK bit error rate at received power `rx_dbm` over the noise floor.
double bit_error_rate(const RadioConfig& c, double rx_dbm);
// Probability a message of `bytes` is lost at received power `rx_dbm`.
double packet_error_rate(const RadioConfig& c, double rx_dbm, std::size_t bytes);

}  // namespace garcia::net

#include "episode/radio_json.h"

#include <stdexcept>

namespace garcia::episode {

using nlohmann::json;

namespace {

constexpr const char* kWhat = "scenario";

// The block's numeric fields and where they live in net::RadioConfig.
struct NumberField {
  const char* key;
  double net::RadioConfig::*member;
};
constexpr NumberField kNumbers[] = {
    {"range_m", &net::RadioConfig::range_m},
    {"drop_prob", &net::RadioConfig::drop_prob},
    {"antenna_height_m", &net::RadioConfig::antenna_height_m},
    {"capacity_bps", &net::RadioConfig::capacity_bps},
    {"tx_power_dbm", &net::RadioConfig::tx_power_dbm},
    {"l0_db", &net::RadioConfig::l0_db},
    {"d0_m", &net::RadioConfig::d0_m},
    {"exponent", &net::RadioConfig::exponent},
    {"sigma_db", &net::RadioConfig::sigma_db},
    {"noise_floor_dbm", &net::RadioConfig::noise_floor_dbm},
};

bool same(const net::RadioConfig& a, const net::RadioConfig& b) {
  for (const NumberField& f : kNumbers) {
    if (a.*f.member != b.*f.member) return false;
  }
  return a.model == b.model && a.walls == b.walls && a.per_byte == b.per_byte;
}

}  // namespace

void set_radio_model(RadioSpec* r, const std::string& name, const std::string& field) {
  if (std::optional<net::RadioConfig> p = net::radio_preset(name)) {
    r->config = *p;
  } else if (std::optional<net::RadioModel> m = net::parse_radio_model(name)) {
    r->config = net::RadioConfig{};
    r->config.model = *m;
  } else {
    throw std::invalid_argument(field + ": '" + name +
                                "' is not a radio model; use perfect, disc, log-distance or a "
                                "preset (" + net::radio_preset_names() + ")");
  }
  r->model = name;
}

void read_radio(ObjectReader& top, Scenario* s) {
  if (!top.has("radio")) return;
  ObjectReader r = top.object("radio");
  RadioSpec& spec = s->radio;
  std::string model = spec.model;
  r.get("model", &model);
  try {
    set_radio_model(&spec, model, "radio.model");
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(kWhat) + ": " + e.what());
  }
  for (const NumberField& f : kNumbers) r.get(f.key, &(spec.config.*f.member));
  r.get("walls", &spec.config.walls);
  r.get("per_byte", &spec.config.per_byte);
  if (r.has("host_cell")) {
    ObjectReader c = r.object("host_cell");
    Cell cell;
    c.get("row", &cell.row, true);
    c.get("col", &cell.col, true);
    c.reject_unknown();
    spec.host_cell = cell;
  }
  r.reject_unknown();
}

void check_radio(const Scenario& s) {
  try {
    net::check_radio_config(s.radio.config);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(kWhat) + ": " + e.what() +
                                " (the radio block, docs/radio.md)");
  }
  if (s.radio.host_cell && (s.radio.host_cell->row < 0 || s.radio.host_cell->col < 0)) {
    throw std::invalid_argument(std::string(kWhat) +
                                ": radio.host_cell: row and col must be >= 0 (a map cell)");
  }
}

void radio_to_json(const Scenario& s, json* out) {
  const RadioSpec& r = s.radio;
  if (r.model == "perfect" && same(r.config, net::RadioConfig{}) && !r.host_cell) return;
  json j = {{"model", r.model}};
  for (const NumberField& f : kNumbers) j[f.key] = r.config.*f.member;
  j["walls"] = r.config.walls;
  j["per_byte"] = r.config.per_byte;
  if (r.host_cell) j["host_cell"] = {{"row", r.host_cell->row}, {"col", r.host_cell->col}};
  (*out)["radio"] = j;
}

}  // namespace garcia::episode

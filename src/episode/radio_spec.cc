#include "episode/radio_spec.h"

#include <set>
#include <stdexcept>

#include "episode/field_json.h"

namespace garcia::episode {

namespace {

constexpr const char* kWhat = "scenario";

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
                                "preset (" +
                                net::radio_preset_names() + ")");
  }
  r->model = name;
}

void resolve_radio(const nlohmann::json& block, RadioSpec* r) {
  RadioSpec resolved;
  try {
    set_radio_model(&resolved, r->model, "radio.model");
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(kWhat) + ": " + e.what());
  }
  ObjectReader o(block, kWhat, "radio");
  std::set<std::string> given;
  FieldReader again(o, &given);
  fields(resolved, again);
  *r = resolved;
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

}  // namespace garcia::episode

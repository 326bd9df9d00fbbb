#include "cli/scenario_options.h"

#include <cstdint>
#include <exception>

#include <algorithm>
#include <type_traits>

#include "episode/default_scenario.h"
#include "episode/field_catalog.h"
#include "episode/scenario_fields.h"
#include "physics/scene_builder.h"

namespace garcia::cli {

std::string registry_help(const std::string& help) {
  // Help texts are built before any command runs: a binary without its data (a copy outside
  // its install) must still print --version and --help, so the arena list is then empty.
  std::string models;
  try {
    models = default_models_dir();
  } catch (const std::exception&) {
    models.clear();
  }
  return episode::expand_registries(help, models);
}

void add_field_options(CLI::App* cmd, episode::ScenarioOverrides* o,
                       const std::vector<std::string>& only) {
  const std::vector<episode::FieldInfo> all = episode::list_fields(episode::default_scenario());
  auto add = [&](const char* option, const char* path, auto& member, const char* note) {
    if (!only.empty() && std::find(only.begin(), only.end(), option) == only.end()) return;
    const episode::FieldInfo& f = episode::field_at(all, path);
    std::string help = registry_help(f.help) + " (" + path + ")";
    if (*note != '\0') help += "; " + std::string(note);
    const std::string value = episode::value_text(f.value);
    help += "; default: the scenario's, " + (value.empty() ? std::string("none") : value);
    using T = typename std::decay_t<decltype(member)>::value_type;
    CLI::Option* opt = nullptr;
    if constexpr (std::is_same_v<T, bool>) {  // a flag: given, it sets the field true
      opt = cmd->add_flag_function(
          option, [&member](std::int64_t n) { member = n > 0; }, help);
    } else if constexpr (episode::NamedEnum<T>) {
      opt = cmd->add_option_function<std::string>(
          option, [&member](const std::string& name) { member = episode::enum_from_name<T>(name); },
          help);
    } else {
      opt = cmd->add_option(option, member, help);
    }
    if (!f.choices.empty()) opt->check(CLI::IsMember(f.choices));
    if constexpr (std::is_unsigned_v<T> && !std::is_same_v<T, bool>) {
      opt->check(CLI::NonNegativeNumber);
    }
  };
  episode::field_options(*o, add);
}

}  // namespace garcia::cli

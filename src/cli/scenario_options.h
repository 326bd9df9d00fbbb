// The `arena run` options that set one scenario field each (episode::field_options), added to
// a CLI11 command: help text and default from the field's declaration (scenario_fields.h),
// registry lists expanded, enum choices checked. Also used by `arena bench episode`.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "episode/overrides.h"

namespace garcia::cli {

// Adds the field options to `cmd`, writing into `*o`; with `only`, just the options it names.
void add_field_options(CLI::App* cmd, episode::ScenarioOverrides* o,
                       const std::vector<std::string>& only = {});
// A help text with {allocators}, {planners} and {arenas} expanded from the registries and the
// default models directory (episode::expand_registries).
std::string registry_help(const std::string& help);

}  // namespace garcia::cli

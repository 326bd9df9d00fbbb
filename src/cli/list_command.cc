// `arena list [arenas|allocators|planners]`: what a scenario may name.
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "alloc/registry.h"
#include "plan/planner.h"
#include "cli/commands.h"
#include "episode/catalog.h"
#include "physics/generated_arena.h"
#include "physics/scene_builder.h"

namespace garcia::cli {

namespace {

void print_arenas(const std::string& models_dir) {
  const episode::Catalog c = episode::builtin_catalog(models_dir);
  std::printf("arenas (%s/arenas):\n", models_dir.c_str());
  for (const auto& a : c.arenas) {
    std::printf("  %-18s %s, %.1f x %.1f m\n", a.name.c_str(), a.grid.describe().c_str(),
                a.grid.width(), a.grid.height());
  }
  std::printf(
      "  %-18s generated: R x C cells of 0.5 m (1..%d each), walls only, e.g. open-100x100\n",
      kGeneratedArenaPattern, kMaxGeneratedSide);
}

// Built-ins, then the plugins given, each with its kind (and a plugin with its path).
void print_allocators(const std::vector<std::string>& plugins) {
  alloc::AllocatorRegistry reg;
  for (const std::string& p : plugins) {
    try {
      reg.load_plugin(p);
    } catch (const std::runtime_error& e) {
      throw CommandError(2, e.what());
    }
  }
  std::printf("allocators:\n");
  for (const auto& a : reg.list()) {
    std::printf("  %-26s %s [%s%s]\n", a.name.c_str(), a.description.c_str(),
                alloc::kind_of(a).c_str(),
                a.source == "built-in" ? "" : ("; plugin " + a.source).c_str());
  }
}

void print_planners() {
  std::printf("planners:\n");
  for (const auto& p : plan::planner_list()) {
    std::printf("  %-26s %s\n", p.name.c_str(), p.description.c_str());
  }
}

}  // namespace

CLI::App* add_list_command(CLI::App& app) {
  CLI::App* cmd =
      app.add_subcommand("list", "List the arenas, allocators and planners a scenario may name");
  auto what = std::make_shared<std::string>("all");
  cmd->add_option("what", *what, "arenas, allocators, planners or all")
      ->capture_default_str()
      ->check(CLI::IsMember({"arenas", "allocators", "planners", "all"}));
  auto plugins = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--allocator-plugin", *plugins,
                  "also list the allocator of this plugin library (repeatable)");
  cmd->callback([what, plugins] {
    const std::string models = default_models_dir();
    if (*what == "arenas" || *what == "all") print_arenas(models);
    if (*what == "allocators" || *what == "all") print_allocators(*plugins);
    if (*what == "planners" || *what == "all") print_planners();
  });
  return cmd;
}

}  // namespace garcia::cli

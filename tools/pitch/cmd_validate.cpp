// `pitch validate WORLD.yaml [--set k=v]...`: load strictly, print a one-screen summary.
#include <iostream>

#include "tools/pitch/commands.h"
#include "worlds/world_loader.h"

namespace pitch::cli {

void add_validate(CLI::App& app, CliContext& ctx) {
  struct Options {
    std::string world;
    std::vector<std::string> overrides;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("validate", "Check a world file and print its summary");
  sub->add_option("world", opt->world, "World file (YAML)")->required();
  sub->add_option("--set", opt->overrides, "Override a key: key.path=value (value as YAML)");
  sub->callback([opt, &ctx] {
    const worlds::World w = worlds::load_world(opt->world, opt->overrides);
    std::cout << worlds::describe(w) << "ok\n";
    ctx.exit_code = 0;
  });
}

}  // namespace pitch::cli

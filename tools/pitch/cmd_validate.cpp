// `pitch validate WORLD.yaml [--set k=v]...`: load strictly, print a one-screen summary.
#include <iostream>

#include "tools/pitch/commands.h"
#include "tools/runs/request.h"

namespace pitch::cli {

void add_validate(CLI::App& app, CliContext& ctx) {
  auto opt = std::make_shared<WorldRequest>();
  auto world = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("validate", "Check a world file and print its summary");
  sub->add_option("world", *world, "World file (YAML)")->required();
  sub->add_option("--set", opt->sets, "Override a key: key.path=value (value as YAML)");
  sub->callback([opt, world, &ctx] {
    opt->world = *world;
    std::cout << validate_world(*opt) << "ok\n";
    ctx.exit_code = 0;
  });
}

}  // namespace pitch::cli

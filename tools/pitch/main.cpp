// pitch: the command line. Errors are one line on stderr; exit 0 ok, 1 runtime, 2 usage/config.
#include <cstdio>
#include <iostream>

#include "tools/pitch/cli_error.h"
#include "tools/pitch/commands.h"
#include "tools/runs/request.h"
#include "tools/runs/run_files.h"

int main(int argc, char** argv) {
  using namespace pitch::cli;
  CLI::App app{"pitch: a Box2D robot-soccer simulator for tabular reinforcement learning", "pitch"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(PITCH_VERSION " (" PITCH_GIT_REVISION ")"));
  CliContext ctx;
  ctx.command = command_line(argc, argv);
  add_validate(app, ctx);
  add_simulate(app, ctx);
  add_train(app, ctx);
  add_eval(app, ctx);
  add_render(app, ctx);
  add_sweep(app, ctx);
  add_report(app, ctx);
  add_reproduce(app, ctx);
  add_check(app, ctx);
  add_diff(app, ctx);
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "pitch: unknown command '" << argv[1] << "' (commands: " << names << ")\n";
      return kExitUsage;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "pitch: " << e.what() << " (see pitch --help)\n";
    return kExitUsage;
  } catch (const UsageError& e) {
    std::cerr << "pitch: " << e.what() << "\n";
    return kExitUsage;
  } catch (...) {  // the run engine's errors: bad input exits 2, a runtime failure 1
    const pitch::runs::ErrorReport report = pitch::runs::report_error();
    std::cerr << report.line << "\n";
    return report.input ? kExitUsage : kExitRuntime;
  }
  return ctx.exit_code;
}

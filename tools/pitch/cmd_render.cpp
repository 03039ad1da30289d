// `pitch render RUN [--episodes 1,10,20,last] [--out DIR] [--no-grid] [--size WxH] [--html]
// [--quiet]`: draws a run's recorded training trajectories (one image each and overlaid) and its
// greedy path; with --html, writes instead one replay.html that plays the recorded episodes
// (of a run or of a `pitch simulate` directory).
#include <iostream>

#include "tools/pitch/cli_error.h"
#include "tools/pitch/commands.h"
#include "tools/report/replay_html.h"
#include "tools/report/run_render.h"
#include "tools/runs/experiment.h"
#include "tools/runs/output_files.h"
#include "tools/runs/run_files.h"
#include "tools/runs/run_reader.h"

namespace pitch::cli {

void add_render(CLI::App& app, CliContext& ctx) {
  struct Options {
    std::string run;
    RenderRunOptions render;
    std::string out;
    bool no_grid = false;
    bool html = false;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("render", "Draw a run's trajectories and greedy path to PNG");
  sub->add_option("run", opt->run, "Run directory (from pitch train)")->required();
  sub->add_option("--episodes", opt->render.episodes,
                  "Episodes to draw, e.g. 1,10,20,last (default: all recorded)");
  sub->add_option("--out", opt->out,
                  "Image directory (default RUN/images); absent, empty or an earlier render's");
  sub->add_option("--width", opt->render.width, "Image width in pixels (default 800)")
      ->check(kDecimal)
      ->check(CLI::Range(64, 8192));
  sub->add_option("--height", opt->render.height, "Image height in pixels (default 560)")
      ->check(kDecimal)
      ->check(CLI::Range(64, 8192));
  sub->add_flag("--no-grid", opt->no_grid, "Do not draw the area grid");
  sub->add_flag("--html", opt->html,
                "Write one replay.html (player and episodes inline) instead of the PNGs");
  sub->add_flag("--quiet", opt->quiet, "Print nothing");
  sub->callback([opt, &ctx] {
    RenderRunOptions o = opt->render;
    o.out = opt->out;
    o.grid = !opt->no_grid;
    try {  // the list's syntax, before anything is read or written
      runs::parse_episode_list(o.episodes, UINT64_MAX, true);
    } catch (const runs::InputError& e) {
      throw UsageError(std::string("--episodes: ") + e.what());
    }
    std::vector<std::filesystem::path> files;
    try {
      // The run is checked (and a replay read whole) before anything is written.
      const Replay replay = opt->html ? read_replay(opt->run, o.episodes) : Replay{};
      if (!o.out.empty()) {
        // Another directory follows the one output-directory rule (an images directory).
        if (!opt->html) (void)runs::read_run(opt->run);
        runs::prepare_output_dir(o.out, "images");
      }
      if (opt->html) {
        const std::filesystem::path dir =
            o.out.empty() ? std::filesystem::path(opt->run) / "images" : o.out;
        std::filesystem::create_directories(dir);
        runs::write_file_atomic(dir / "replay.html",
                                replay_html(replay, {o.width, o.height, o.grid}));
        files.push_back(dir / "replay.html");
      } else {
        files = render_run(opt->run, o);
      }
    } catch (const runs::InputError& e) {
      const std::string what = e.what();
      if (what.rfind("episode list", 0) != 0) throw;
      throw UsageError("--episodes: " + what);
    }
    if (!o.out.empty()) {
      nlohmann::json manifest = runs::directory_manifest("images");
      manifest["run"] = opt->run;
      runs::write_json(o.out / runs::kManifestFile, manifest);
    }
    if (!opt->quiet)
      for (const auto& f : files) std::cout << f.string() << "\n";
    ctx.exit_code = 0;
  });
}

}  // namespace pitch::cli

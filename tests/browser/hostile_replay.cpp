// The replay page of a real run with hostile text where a name would go: pitch's loaders refuse
// such names (worlds/name_rule.h), so this program puts them into the page writer directly, to
// test in Chromium that the page's one escaping rule (tools/report/html.h) runs no script.
//   hostile_replay RUN_DIR TEXT OUT.html
#include <exception>
#include <iostream>

#include "tools/report/replay_html.h"
#include "tools/runs/output_files.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: hostile_replay RUN_DIR TEXT OUT.html\n";
    return 2;
  }
  try {
    pitch::report::Replay replay = pitch::report::read_replay(argv[1], "");
    replay.title = argv[2];
    for (auto& ep : replay.episodes) ep.caption = argv[2];
    pitch::runs::write_file_atomic(argv[3], pitch::report::replay_html(replay));
  } catch (const std::exception& e) {
    std::cerr << "hostile_replay: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

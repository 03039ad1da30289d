// libFuzzer target: summary.json as `pitch report` uses it (types of every figure, null
// converged_episode, episodes, wall_seconds). The input is the summary.json of an otherwise
// valid run directory (tools/fuzz/fuzz_report_common.h). Only InputError may come out.
#include <cstdint>
#include <string>

#include "tools/fuzz/fuzz_report_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pitch::fuzz::BaseRun run = pitch::fuzz::base_run();
  run.summary.assign(reinterpret_cast<const char*>(data), size);
  pitch::fuzz::report_pipeline(pitch::fuzz::scratch_dir() / "summary_run", run);
  return 0;
}

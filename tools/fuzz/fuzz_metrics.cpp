// libFuzzer target: metrics.csv as `pitch report` uses it (read_metrics, then the learning
// curves and final means of every column). The input is the metrics.csv of an otherwise valid
// run directory (tools/fuzz/fuzz_report_common.h). Only InputError may come out.
#include <cstdint>
#include <string>

#include "tools/fuzz/fuzz_report_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pitch::fuzz::BaseRun run = pitch::fuzz::base_run();
  run.metrics.assign(reinterpret_cast<const char*>(data), size);
  pitch::fuzz::report_pipeline(pitch::fuzz::scratch_dir() / "metrics_run", run);
  return 0;
}

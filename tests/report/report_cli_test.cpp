// `pitch report` through the binary: bad inputs are one line and exit 2. What the report says
// of real sweeps is tested in process (report_sweeps_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "tests/cli/cli_runner.h"

namespace pitch::testing {
namespace {

namespace fs = std::filesystem;

TEST(ReportCliErrors, BadInputsAreOneLineExitTwo) {
  TempDir tmp("report_bad");
  fs::create_directories(tmp.path() / "empty");
  CommandResult r = run_pitch("report " + (tmp.path() / "empty").string() + " --out " +
                              (tmp.path() / "o").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not a run directory"), std::string::npos) << r.err;
  std::ofstream(tmp.path() / "empty" / "index.json") << "{not json";
  r = run_pitch("report " + (tmp.path() / "empty").string() + " --out " +
                (tmp.path() / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("index.json"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
}  // namespace pitch::testing

// `pitch render --html` through the command line: the replay page carries every recorded row of
// the run's files (quantised to 1 mm, ticks exact, goals and steals as events), is the same bytes
// for the same run, and bad values are refused with exit 2 before anything is written.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.h"

namespace pitch::testing {
namespace {

namespace fs = std::filesystem;
const std::string kWorlds = std::string(PITCH_SOURCE_DIR) + "/worlds/";

/// The JSON of a replay page (<script id="pitch-replay-data">).
nlohmann::json page_data(const std::string& html) {
  const std::string open = "id=\"pitch-replay-data\">";
  const auto a = html.find(open);
  const auto b = html.find("</script>", a);
  EXPECT_NE(a, std::string::npos);
  return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}

std::vector<std::uint8_t> unbase64(const std::string& s) {
  std::vector<std::uint8_t> out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (char c : s) {
    int v = c >= 'A' && c <= 'Z'   ? c - 'A'
            : c >= 'a' && c <= 'z' ? c - 'a' + 26
            : c >= '0' && c <= '9' ? c - '0' + 52
            : c == '+'             ? 62
            : c == '/'             ? 63
                                   : -1;
    if (v < 0) continue;
    acc = acc << 6 | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) out.push_back(static_cast<std::uint8_t>(acc >> (bits -= 8)));
  }
  return out;
}

/// Little-endian signed integers of `width` bytes.
std::vector<std::int64_t> ints(const std::string& b64, int width) {
  const auto b = unbase64(b64);
  std::vector<std::int64_t> out;
  for (std::size_t i = 0; i + width <= b.size(); i += width) {
    std::uint64_t v = 0;
    for (int k = 0; k < width; ++k) v |= std::uint64_t{b[i + k]} << (8 * k);
    const std::uint64_t sign = std::uint64_t{1} << (8 * width - 1);
    out.push_back(static_cast<std::int64_t>((v ^ sign)) - static_cast<std::int64_t>(sign));
  }
  return out;
}

std::vector<std::vector<double>> csv_rows(const fs::path& file, std::vector<std::string>& names) {
  std::istringstream in(slurp(file));
  std::string line;
  std::getline(in, line);
  names.clear();
  std::stringstream h(line);
  for (std::string n; std::getline(h, n, ',');) names.push_back(n);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) v.push_back(c == "none" ? 0.0 : std::stod(c));
    rows.push_back(v);
  }
  return rows;
}

TEST(ReplayCli, TeamReplayCarriesEveryRecordedRowAndIsTheSameBytesForTheSameRun) {
  TempDir dir("replay_team");
  const fs::path run = dir.path() / "team";
  // Seed 4: its recorded episodes 1 and 6 of the shipped world have goals and steals to check.
  ASSERT_EQ(run_pitch("train " + kWorlds + "confrontation_2v2.yaml --episodes 6 --seed 4 " +
                      "--record-episodes 1,last --quiet --out " + run.string())
                .exit_code,
            0);
  const CommandResult r = run_pitch("render " + run.string() + " --html");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, (run / "images" / "replay.html").string() + "\n");
  const std::string html = slurp(run / "images" / "replay.html");
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);  // nothing loaded from beside the page
  const nlohmann::json j = page_data(html);
  ASSERT_EQ(j["episodes"].size(), 2u);
  EXPECT_EQ(j["robots"].size(), 4u);
  const double q = j["q"].get<double>(), hq = j["hq"].get<double>();
  std::size_t events = 0;
  for (const auto& ep : j["episodes"]) {
    const int e = ep["episode"].get<int>();
    char name[64];
    std::snprintf(name, sizeof name, "episode_%04d_team.csv", e);
    std::vector<std::string> names;
    const auto rows = csv_rows(run / "trajectories" / name, names);
    ASSERT_EQ(ep["n"].get<std::size_t>(), rows.size()) << name;
    const auto dticks = ints(ep["ticks"], 4), ball = ints(ep["ball"], 2),
               poses = ints(ep["poses"], 2);
    ASSERT_EQ(poses.size(), rows.size() * 4 * 3);
    std::int64_t tick = 0;
    std::vector<std::pair<std::size_t, std::string>> want;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      tick += dticks[i];
      EXPECT_EQ(tick, static_cast<std::int64_t>(rows[i][0])) << name << " row " << i;
      EXPECT_NEAR(ball[2 * i] * q, rows[i][1], 0.5 * q + 1e-9);
      EXPECT_NEAR(ball[2 * i + 1] * q, rows[i][2], 0.5 * q + 1e-9);
      for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_NEAR(poses[3 * (4 * i + k)] * q, rows[i][6 + 3 * k], 0.5 * q + 1e-9);
        EXPECT_NEAR(poses[3 * (4 * i + k) + 1] * q, rows[i][7 + 3 * k], 0.5 * q + 1e-9);
        const double h = rows[i][8 + 3 * k];
        EXPECT_NEAR(poses[3 * (4 * i + k) + 2] * hq, std::atan2(std::sin(h), std::cos(h)), 1e-4);
      }
      if (rows[i][5] >= 0) want.push_back({i, "goal"});
      if (rows[i][4] >= 0) want.push_back({i, "steal"});
    }
    std::vector<std::pair<std::size_t, std::string>> got;
    for (const auto& ev : ep["events"])
      if (ev[1] != "possession")
        got.push_back({ev[0].get<std::size_t>(), ev[1].get<std::string>()});
    EXPECT_EQ(got, want) << name;
    events += got.size();
  }
  EXPECT_GT(events, 0u) << "the run records goals or steals to check";
  // Same run, same bytes; into another directory with --out, with its manifest.
  const fs::path out = dir.path() / "pages";
  ASSERT_EQ(run_pitch("render " + run.string() + " --html --quiet --out " + out.string()).exit_code,
            0);
  EXPECT_EQ(slurp(out / "replay.html"), html);
  EXPECT_TRUE(fs::exists(out / "manifest.json"));

  // A damaged trajectory file is a located error, and the page written before is kept.
  const fs::path file = run / "trajectories" / "episode_0001_team.csv";
  std::string csv = slurp(file);
  const auto second_row = csv.find('\n', csv.find('\n') + 1) + 1;
  csv.replace(csv.find(',', second_row) + 1, 1, "x");
  std::ofstream(file) << csv;
  const CommandResult bad = run_pitch("render " + run.string() + " --html");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("episode_0001_team.csv:3: bad number"), std::string::npos) << bad.err;
  EXPECT_EQ(slurp(run / "images" / "replay.html"), html);
}

TEST(ReplayCli, BadValuesAreRefusedWithExit2AndNothingWritten) {
  TempDir dir("replay_bad");
  const fs::path run = dir.path() / "bf";
  ASSERT_EQ(run_pitch("train " + kWorlds + "ball_finding_402.yaml --episodes 6 " +
                      "--record-episodes 1,last --quiet --out " + run.string())
                .exit_code,
            0);
  fs::create_directories(run / "images");
  std::ofstream(run / "images" / "replay.html") << "earlier";
  const auto refused = [&](const std::string& args, const std::string& message) {
    const CommandResult r = run_pitch(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  };
  refused("render " + run.string() + " --html --episodes 3", "recorded: 1, 6");
  refused("render " + run.string() + " --html --episodes bogus", "--episodes");
  refused("render " + run.string() + " --html --width 10", "--width");
  EXPECT_EQ(slurp(run / "images" / "replay.html"), "earlier");  // nothing already written lost

  const fs::path grid = dir.path() / "grid";
  ASSERT_EQ(run_pitch("train " + kWorlds + "gridworld/cliff.yaml --episodes 3 --quiet --out " +
                      grid.string())
                .exit_code,
            0);
  refused("render " + grid.string() + " --html", "records no trajectories");
  EXPECT_FALSE(fs::exists(grid / "images" / "replay.html"));

  const fs::path sim = dir.path() / "sim";
  ASSERT_EQ(run_pitch("simulate " + kWorlds + "msrs_field.yaml --seconds 1 --quiet --format " +
                      "jsonl --out " + sim.string())
                .exit_code,
            0);
  refused("render " + sim.string() + " --html", "--format csv");
  refused("render " + sim.string() + " --html --episodes 1", "a simulation has one recording");
  EXPECT_FALSE(fs::exists(sim / "images"));
}

TEST(ReplayCli, SimulationReplayMarksTheGoalsOfItsScore) {
  TempDir dir("replay_sim");
  const fs::path sim = dir.path() / "sim";
  ASSERT_EQ(run_pitch("simulate " + kWorlds + "confrontation_2v2.yaml --seconds 40 --quiet --out " +
                      sim.string())
                .exit_code,
            0);
  ASSERT_EQ(run_pitch("render " + sim.string() + " --html --quiet").exit_code, 0);
  const nlohmann::json j = page_data(slurp(sim / "images" / "replay.html"));
  ASSERT_EQ(j["episodes"].size(), 1u);
  const auto summary = nlohmann::json::parse(slurp(sim / "summary.json"));
  int goals[2] = {0, 0};
  for (const auto& ev : j["episodes"][0]["events"])
    if (ev[1] == "goal") ++goals[ev[2].get<int>()];
  EXPECT_GT(summary["goals_home"].get<int>() + summary["goals_away"].get<int>(), 0);
  EXPECT_EQ(goals[0], summary["goals_home"].get<int>());
  EXPECT_EQ(goals[1], summary["goals_away"].get<int>());
  EXPECT_EQ(j["kind"], "simulate");
}

}  // namespace
}  // namespace pitch::testing

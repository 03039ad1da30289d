// Path comparisons (tools/check/path_compare.h) on hand-made paths, and golden files
// (tools/check/golden_file.h): a round trip, and malformed files refused at their line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "tools/check/golden_file.h"
#include "tools/check/path_compare.h"
#include "tools/runs/errors.h"

namespace pitch::check {
namespace {

namespace fs = std::filesystem;
using runs::InputError;

TEST(PathCompare, FirstDivergenceAndEditDistanceOfHandMadePaths) {
  const std::vector<std::int64_t> a = {1, 2, 3, 4, 5};
  EXPECT_EQ(first_divergence(a, a), -1);
  EXPECT_EQ(first_divergence(a, std::vector<std::int64_t>{1, 2, 9, 4, 5}), 2);
  EXPECT_EQ(first_divergence(a, std::vector<std::int64_t>{1, 2, 3}), 3);  // a prefix
  EXPECT_EQ(edit_distance(a, a), 0);
  EXPECT_EQ(edit_distance(a, std::vector<std::int64_t>{1, 2, 9, 4, 5}), 1);  // substitution
  EXPECT_EQ(edit_distance(a, std::vector<std::int64_t>{1, 3, 4, 5}), 1);     // deletion
  EXPECT_EQ(edit_distance(a, std::vector<std::int64_t>{}), 5);
  EXPECT_EQ(edit_distance(std::vector<std::int64_t>{7, 8}, std::vector<std::int64_t>{8, 7}), 2);
}

TEST(PathCompare, DiscreteFrechetDistanceOfHandMadePolylines) {
  const std::vector<sim::Vec2> a = {{0, 0}, {1, 0}, {2, 0}};
  EXPECT_DOUBLE_EQ(frechet_distance(a, a), 0.0);
  // The same line 0.5 m higher.
  EXPECT_DOUBLE_EQ(frechet_distance(a, std::vector<sim::Vec2>{{0, 0.5}, {1, 0.5}, {2, 0.5}}), 0.5);
  // One excursion of 3 m in the middle dominates.
  EXPECT_DOUBLE_EQ(frechet_distance(a, std::vector<sim::Vec2>{{0, 0}, {1, 3}, {2, 0}}), 3.0);
  // Order matters (unlike the Hausdorff distance): the reversed line is 2 m away at the ends.
  EXPECT_DOUBLE_EQ(frechet_distance(a, std::vector<sim::Vec2>{{2, 0}, {1, 0}, {0, 0}}), 2.0);
  // A denser sampling of the same line: the discrete distance sees the half-spacing 0.5 m.
  EXPECT_DOUBLE_EQ(
      frechet_distance(a, std::vector<sim::Vec2>{{0, 0}, {0.5, 0}, {1, 0}, {1.5, 0}, {2, 0}}), 0.5);
  EXPECT_TRUE(std::isinf(frechet_distance(a, std::vector<sim::Vec2>{})));
}

class GoldenFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("pitch_golden_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

TEST_F(GoldenFile, RoundTripsEveryType) {
  Golden p;
  p.pitch_version = "0.1.0";
  p.world = "w";
  p.world_hash = 0x0123456789abcdefULL;
  p.run_hash = 42;
  p.seed = 7;
  p.source = "c.yaml c";
  p.path = {125, 126, 146};
  p.grid_cols = 20;
  p.grid_rows = 10;
  const fs::path pf = write("p.path", golden_text(p));
  const Golden back = read_golden(pf, GoldenType::kPath);
  EXPECT_TRUE(same_golden_content(back, p));
  EXPECT_EQ(back.path, p.path);
  EXPECT_EQ(back.grid_cols, 20);
  EXPECT_EQ(back.grid_rows, 10);
  EXPECT_EQ(back.world_hash, p.world_hash);
  EXPECT_EQ(back.seed, 7u);

  Golden t = p;
  t.type = GoldenType::kTrajectory;
  t.path.clear();
  t.trajectory = {{-1.0, -0.5}, {0.12345, 0.5}};
  const Golden tb = read_golden(write("t.trajectory", golden_text(t)), GoldenType::kTrajectory);
  ASSERT_EQ(tb.trajectory.size(), 2u);
  EXPECT_DOUBLE_EQ(tb.trajectory[1].x, 0.1235);  // 0.1 mm resolution

  Golden q = p;
  q.type = GoldenType::kTable;
  q.path.clear();
  q.grid_cols = q.grid_rows = 0;
  q.states = 10;
  q.actions = 5;
  q.greedy_actions = {{2, 4}, {7, 0}};
  const Golden qb = read_golden(write("q.table", golden_text(q)), GoldenType::kTable);
  EXPECT_EQ(qb.greedy_actions, q.greedy_actions);
  // Another type is refused, not misread.
  EXPECT_THROW(read_golden(pf, GoldenType::kTable), InputError);
}

TEST_F(GoldenFile, AFormatOnePathHasNoGridAndAFormatTwoPathNeedsOne) {
  Golden p;
  p.pitch_version = "0.1.0";
  p.world = "w";
  p.source = "c.yaml c";
  p.path = {3, 4};
  p.grid_cols = 5;
  p.grid_rows = 4;
  std::string v1 = golden_text(p);
  v1.replace(v1.find("pitch-golden 2"), 14, "pitch-golden 1");
  v1.erase(v1.find("grid: 5 4\n"), 10);
  const Golden old = read_golden(write("v1.path", v1), GoldenType::kPath);
  EXPECT_EQ(old.path, p.path);
  EXPECT_EQ(old.grid_cols, 0);  // not recorded: compared as today's grid
  EXPECT_FALSE(same_golden_content(old, p));

  std::string no_grid = golden_text(p);
  no_grid.erase(no_grid.find("grid: 5 4\n"), 10);
  const fs::path f = write("nogrid.path", no_grid);
  try {
    read_golden(f, GoldenType::kPath);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), f.string() + ":10: expected `grid: ...`");
  }
  std::string zero = golden_text(p);
  zero.replace(zero.find("grid: 5 4"), 9, "grid: 0 4");
  const fs::path z = write("zero.path", zero);
  try {
    read_golden(z, GoldenType::kPath);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              z.string() + ":10: grid: expected `cols rows` (two whole numbers from 1 to 100000)");
  }
}

TEST_F(GoldenFile, RefusesMalformedFilesAtTheirLine) {
  Golden q;
  q.type = GoldenType::kTable;
  q.states = 10;
  q.actions = 5;
  q.greedy_actions = {{2, 4}, {7, 0}};
  std::string text = golden_text(q);
  text.replace(text.find("7 0"), 3, "7 5");  // action 5 of 5
  const fs::path f = write("bad.table", text);
  try {
    read_golden(f, GoldenType::kTable);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), f.string() + ":14: state 7 or action 5 out of range");
  }
  std::string hash = golden_text(q);
  hash.replace(hash.find("world_hash: ") + 12, 1, "x");
  try {
    read_golden(write("hash.table", hash), GoldenType::kTable);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":6: world_hash: expected 16 hex digits"),
              std::string::npos);
  }
  const std::string cut = golden_text(q).substr(0, golden_text(q).rfind("7 0"));
  EXPECT_THROW(read_golden(write("cut.table", cut), GoldenType::kTable), InputError);
}

}  // namespace
}  // namespace pitch::check

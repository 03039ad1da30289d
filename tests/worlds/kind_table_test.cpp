// The kind table of worlds/ (worlds/kind_table.h): one entry per ExperimentKind, each named once,
// each kind with its reader, checks and key rules, and the shipped worlds read back as their kind.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "worlds/kind_table.h"
#include "worlds/world_loader.h"

namespace pitch::worlds {
namespace {

constexpr ExperimentKind kEveryKind[] = {ExperimentKind::kNone,          ExperimentKind::kGridworld,
                                         ExperimentKind::kBallFinding,   ExperimentKind::kShoot,
                                         ExperimentKind::kConfrontation, ExperimentKind::kKeepaway};

World of_kind(ExperimentKind k) {
  World w;
  w.kind = k;
  return w;
}

TEST(KindTable, EveryKindHasOneEntryWithItsOwnName) {
  EXPECT_EQ(kind_entries().size(), std::size(kEveryKind));
  std::set<std::string> names;
  for (ExperimentKind k : kEveryKind) {
    const KindEntry& e = kind_entry(of_kind(k));
    ASSERT_NE(e.name, nullptr);
    EXPECT_EQ(std::string(e.name), kind_name(k));
    EXPECT_TRUE(names.insert(e.name).second) << e.name << " names two kinds";
  }
  EXPECT_EQ(std::string(kind_name(ExperimentKind::kNone)), "none");
}

TEST(KindTable, EveryTrainableKindHasItsReaderChecksAndKeyRules) {
  for (ExperimentKind k : kEveryKind) {
    const KindEntry& e = kind_entry(of_kind(k));
    if (k == ExperimentKind::kNone) {
      EXPECT_EQ(e.read, nullptr);
      continue;
    }
    EXPECT_NE(e.read, nullptr) << e.name;
    EXPECT_NE(e.check, nullptr) << e.name;
    EXPECT_NE(e.unused_key, nullptr) << e.name;
    // A tabular kind says how large its table is; keepaway learns tile weights.
    EXPECT_EQ(e.table_shape != nullptr, e.tables) << e.name;
  }
}

TEST(KindTable, TheShippedWorldsReadBackAsTheirKind) {
  const std::string dir = std::string(PITCH_SOURCE_DIR) + "/worlds/";
  const std::pair<const char*, const char*> worlds[] = {
      {"gridworld/windy.yaml", "gridworld"}, {"ball_finding_402.yaml", "ball_finding"},
      {"shoot_vs_keeper.yaml", "shoot"},     {"confrontation_2v2.yaml", "confrontation"},
      {"keepaway_3v2.yaml", "keepaway"},     {"msrs_field.yaml", "none"}};
  for (const auto& [file, kind] : worlds) {
    const World w = load_world(dir + file);
    EXPECT_EQ(std::string(kind_entry(w).name), kind) << file;
    // The summary names the kind and, with physics, the field.
    const std::string text = describe(w);
    EXPECT_NE(text.find(std::string("experiment ") + kind), std::string::npos) << file;
    EXPECT_EQ(text.find("field      ") != std::string::npos, kind_entry(w).physics) << file;
  }
}

}  // namespace
}  // namespace pitch::worlds

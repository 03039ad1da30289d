// Every experiment kind has an entry in every kind table, one per layer (docs/architecture.md,
// "Adding a kind"): worlds (worlds/kind_table.h), runs (tools/runs/kinds.h), report and check
// (tools/report/report_kinds.h); the Python module's factory is tested by tests/python. Each
// table has as many entries as there are kinds, and a trainable kind has its behaviour in each.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "tools/report/report_kinds.h"
#include "tools/runs/kinds.h"
#include "worlds/kind_table.h"

namespace pitch {
namespace {

using worlds::ExperimentKind;

constexpr ExperimentKind kEveryKind[] = {ExperimentKind::kNone,          ExperimentKind::kGridworld,
                                         ExperimentKind::kBallFinding,   ExperimentKind::kShoot,
                                         ExperimentKind::kConfrontation, ExperimentKind::kKeepaway};

worlds::World of_kind(ExperimentKind k) {
  worlds::World w;
  w.kind = k;
  return w;
}

TEST(KindTables, EveryTableHasOneEntryPerKind) {
  const std::size_t kinds = std::size(kEveryKind);
  EXPECT_EQ(worlds::kind_entries().size(), kinds);
  EXPECT_EQ(runs::experiment_kinds().size(), kinds);
  EXPECT_EQ(report::report_kinds().size(), kinds);
  for (std::size_t i = 0; i < kinds; ++i) {
    // In the order of the enum, and named by the one name table.
    EXPECT_EQ(runs::experiment_kinds()[i].kind, kEveryKind[i]);
    EXPECT_EQ(runs::experiment_kinds()[i].name, worlds::kind_name(kEveryKind[i]));
  }
}

TEST(KindTables, EveryTrainableKindHasItsBehaviourInEveryLayer) {
  std::set<std::size_t> result_types;
  for (ExperimentKind k : kEveryKind) {
    const worlds::World w = of_kind(k);
    const std::string name = worlds::kind_name(k);
    const worlds::KindEntry& world = worlds::kind_entry(w);
    const runs::KindSpec& run = runs::kind_spec(k);
    const report::ReportKind& report = report::report_kind(w);
    if (k == ExperimentKind::kNone) {
      EXPECT_EQ(world.read, nullptr);
      EXPECT_EQ(run.result.read, nullptr);
      EXPECT_EQ(run.evaluate, nullptr);
      EXPECT_EQ(report.render, nullptr);
      continue;
    }
    // worlds: read and checked at load.
    EXPECT_NE(world.read, nullptr) << name;
    EXPECT_NE(world.check, nullptr) << name;
    // runs: trained, evaluated, its results read back (each kind its own result type).
    EXPECT_NE(run.make, nullptr) << name;
    EXPECT_NE(run.evaluate, nullptr) << name;
    ASSERT_NE(run.result.read, nullptr) << name;
    ASSERT_NE(run.result.example, nullptr) << name;
    EXPECT_TRUE(result_types.insert(run.result.index).second) << name << ": a shared result type";
    runs::RunResult r;
    r.kind = run.result.example();
    EXPECT_EQ(r.kind.index(), run.result.index) << name;
    EXPECT_EQ(runs::kind_of(r), k) << name;
    EXPECT_FALSE(run.figures.empty()) << name;
    // report: rendered and (but for the gridworld, which records no trajectories) replayed.
    EXPECT_NE(report.render, nullptr) << name;
    EXPECT_EQ(report.replay == nullptr, k == ExperimentKind::kGridworld) << name;
    if (report.paths) {
      EXPECT_NE(report.paths->grid, nullptr) << name;
      EXPECT_NE(report.paths->centres, nullptr) << name;
      EXPECT_NE(report.paths->background, nullptr) << name;
    }
    if (run.trajectories && k != ExperimentKind::kBallFinding) {
      EXPECT_NE(report.robots, nullptr) << name << ": a match's trajectories without its robots";
    }
  }
}

}  // namespace
}  // namespace pitch

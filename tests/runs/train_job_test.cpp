// pitch::runs training jobs in-process, for every experiment kind: a run trains through the one
// training loop, a stop request checkpoints and resumes byte-identically, and the settings that
// team play used to drop (alpha schedules, table kinds, checkpoints, resume of a finished run)
// take effect or are refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "learning/table_file.h"
#include "tests/runs/run_test_files.h"
#include "tools/runs/confrontation_eval.h"
#include "tools/runs/errors.h"
#include "tools/runs/kinds.h"
#include "tools/runs/run_reader.h"
#include "tools/runs/train_job.h"
#include "worlds/config_error.h"
#include "worlds/world_loader.h"

namespace pitch::runs {
namespace {

namespace fs = std::filesystem;
using testing::fresh;
using testing::kWorlds;
using testing::slurp;

struct Kind {
  const char* name;
  const char* world;
  int episodes;
  std::vector<std::string> overrides;
  std::vector<std::string> figures;  ///< summary.json keys the kind must report
};

std::vector<Kind> kinds() {
  return {
      {"gridworld", "gridworld/windy.yaml", 12, {}, {"greedy_steps"}},
      {"ball_finding", "ball_finding_402.yaml", 6, {}, {"greedy_steps", "converged_episode"}},
      {"shoot", "shoot_vs_keeper.yaml", 12, {"experiment.eval_episodes=4"}, {"goal_rate_greedy"}},
      {"confrontation",
       "confrontation_2v2_tabular.yaml",  // the tabular team learners (checkpoints, tables)
       6,
       {"experiment.eval_episodes=2"},
       {"possession_ratio_home", "curve"}},
      {"keepaway",
       "keepaway_3v2.yaml",
       8,
       {"experiment.eval_episodes=3"},
       {"episode_duration_learned", "simulated_hours"}},
  };
}

worlds::World load(const Kind& k, std::vector<std::string> extra = {}) {
  std::vector<std::string> o = k.overrides;
  o.push_back("training.episodes=" + std::to_string(k.episodes));
  o.insert(o.end(), extra.begin(), extra.end());
  return worlds::load_world(kWorlds + k.world, o);
}

/// Every file of a finished run but summary.json (wall-clock figures) and manifest.json.
std::map<std::string, std::string> files_of(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    if (rel == "summary.json" || rel == "manifest.json") continue;
    out[rel] = slurp(e.path());
  }
  return out;
}

/// summary.json without its wall-clock figures.
nlohmann::json stable_summary(const fs::path& dir) {
  nlohmann::json j = nlohmann::json::parse(slurp(dir / "summary.json"));
  for (const char* k : {"wall_seconds", "decisions_per_second", "physics_steps_per_second"})
    j.erase(k);
  return j;
}

class EveryKind : public ::testing::TestWithParam<Kind> {};

TEST_P(EveryKind, TrainsThroughTheOneLoopWithTypedFigures) {
  const Kind& k = GetParam();
  TrainJob job;
  job.out = fresh(std::string(k.name) + "_plain");
  int progress_calls = 0;
  job.progress = [&](std::int64_t done, std::int64_t total, const std::string&) {
    ++progress_calls;
    EXPECT_LE(done, total);
  };
  const nlohmann::json summary = to_json(train_world(load(k), job));
  EXPECT_EQ(progress_calls, k.episodes);
  EXPECT_EQ(summary.at("episodes").get<int>(), k.episodes);
  for (const auto& f : k.figures) EXPECT_TRUE(summary.contains(f)) << f;
  // metrics.csv: a header and one row per episode, the common columns first.
  const std::string csv = slurp(job.out / "metrics.csv");
  EXPECT_EQ(csv.rfind("episode,steps,return,success,epsilon", 0), 0u) << csv.substr(0, 80);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), k.episodes + 1);
  // Every figure column has a direction in the kind's descriptor (the report ranks by it).
  const worlds::World world = load(k);
  std::istringstream header(csv.substr(0, csv.find('\n')));
  for (std::string column; std::getline(header, column, ',');) {
    if (column != "episode" && column != "epsilon") {
      EXPECT_TRUE(lower_is_better(world.kind, column).has_value()) << k.name << ": " << column;
    }
  }
  EXPECT_EQ(kind_spec(world.kind).name, k.name);
}

TEST_P(EveryKind, StopRequestCheckpointsAndResumeIsByteIdentical) {
  const Kind& k = GetParam();
  TrainJob plain;
  plain.out = fresh(std::string(k.name) + "_whole");
  train_world(load(k), plain);

  TrainJob stopped;
  stopped.out = fresh(std::string(k.name) + "_stopped");
  stopped.checkpoint_every = 0;  // only the stop request writes one
  int episodes_seen = 0;
  stopped.stop = [&] { return ++episodes_seen == 3 ? SIGINT : 0; };
  try {
    train_world(load(k), stopped);
    FAIL() << "the stop request was ignored";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.signal(), SIGINT);
  }
  EXPECT_TRUE(fs::exists(stopped.out / "checkpoint.json"));
  EXPECT_FALSE(fs::exists(stopped.out / "summary.json"));
  // What a kill during a write leaves (a temporary beside its target, in a subdirectory too)
  // is cleaned up by the resume: the finished directory equals the uninterrupted one.
  fs::create_directories(stopped.out / "trajectories");
  std::ofstream(stopped.out / "trajectories" / "episode_0001.csv.tmp.4242.0") << "half";
  std::ofstream(stopped.out / "metrics.csv.tmp.4242.1") << "half";

  TrainJob resume;
  resume.out = stopped.out;
  resume.resume = true;
  train_world(worlds::load_world((stopped.out / "config.yaml").string(), {}), resume);
  EXPECT_EQ(files_of(plain.out), files_of(stopped.out));
  EXPECT_EQ(stable_summary(plain.out), stable_summary(stopped.out));

  // A finished run is not resumed again (team play used to retrain from scratch).
  EXPECT_THROW(train_world(worlds::load_world((stopped.out / "config.yaml").string(), {}), resume),
               InputError);
  EXPECT_EQ(files_of(plain.out), files_of(stopped.out));
}

TEST_P(EveryKind, PeriodicCheckpointsAreWrittenAndRemovedAtTheEnd) {
  const Kind& k = GetParam();
  TrainJob job;
  job.out = fresh(std::string(k.name) + "_periodic");
  job.checkpoint_every = 2;
  bool saw_checkpoint = false;
  job.stop = [&] {
    saw_checkpoint = saw_checkpoint || fs::exists(job.out / "checkpoint.json");
    return 0;
  };
  train_world(load(k), job);
  EXPECT_TRUE(saw_checkpoint);
  EXPECT_FALSE(fs::exists(job.out / "checkpoint.json"));
}

void PrintTo(const Kind& k, std::ostream* os) {
  *os << k.name;
}

INSTANTIATE_TEST_SUITE_P(Kinds, EveryKind, ::testing::ValuesIn(kinds()),
                         [](const auto& info) { return std::string(info.param.name); });

const Kind kTeam = kinds()[3];

std::string team_table(const std::vector<std::string>& extra, const std::string& name) {
  TrainJob job;
  job.out = fresh("team_" + name);
  train_world(load(kTeam, extra), job);
  return slurp(job.out / "q_robot0.qtable");
}

TEST(TeamPlay, AlphaSchedulesTakeEffect) {
  // Team play used to train at the schedule's start value whatever the schedule said.
  const std::string constant = team_table({"learning.alpha=1.0"}, "alpha_one");
  const std::string visits = team_table({"learning.alpha=visits"}, "alpha_visits");
  const std::string decay = team_table(
      {"learning.alpha={start: 1.0, end: 0.1, decay: linear, episodes: 3}"}, "alpha_decay");
  EXPECT_NE(constant, visits);
  EXPECT_NE(constant, decay);
  EXPECT_NE(visits, decay);
}

TEST(TeamPlay, SparseTablesLearnWhatDenseTablesLearn) {
  TrainJob dense, sparse;
  dense.out = fresh("team_dense");
  sparse.out = fresh("team_sparse");
  train_world(load(kTeam, {"learning.table=dense"}), dense);
  train_world(load(kTeam, {"learning.table=sparse"}), sparse);
  EXPECT_EQ(slurp(dense.out / "metrics.csv"), slurp(sparse.out / "metrics.csv"));
  // The setting took effect: the tables are stored in their own kinds.
  EXPECT_NE(slurp(dense.out / "q_robot0.qtable"), slurp(sparse.out / "q_robot0.qtable"));
  EXPECT_EQ(stable_summary(dense.out).at("curve"), stable_summary(sparse.out).at("curve"));
}

TEST(TeamPlay, EveryAlgorithmTrains) {
  for (const char* algo : {"sarsa", "optimized-sarsa", "q-learning", "td0"}) {
    TrainJob job;
    job.out = fresh(std::string("team_algo_") + algo);
    const RunResult r = train_world(load(kTeam, {std::string("learning.algo=") + algo}), job);
    EXPECT_EQ(r.algo, algo);
    const bool shared = std::string(algo) == "optimized-sarsa";  // beta = 1: one team table
    EXPECT_EQ(fs::exists(job.out / "q_robot1.qtable"), !shared) << algo;
    EXPECT_EQ(learning::read_table_header(job.out / "q_robot0.qtable").info.actors,
              shared ? 2u : 1u)
        << algo;
    // The evaluation of the run's files finds the team's one table for both robots.
    std::string report;
    const nlohmann::json eval = evaluate_confrontation_run(read_run(job.out), 2, 7, report);
    EXPECT_EQ(eval.at("episodes"), 2) << algo;
  }
}

TEST(TeamPlay, OptimizedSarsaBelowBetaOneKeepsATablePerRobot) {
  TrainJob job;
  job.out = fresh("team_beta_half");
  train_world(load(kTeam, {"learning.algo=optimized-sarsa", "learning.beta=0.5"}), job);
  EXPECT_TRUE(fs::exists(job.out / "q_robot1.qtable"));
  EXPECT_NE(slurp(job.out / "q_robot0.qtable"), slurp(job.out / "q_robot1.qtable"));
}

TEST(TeamPlay, SameSeedRepeatsDifferentSeedsDiffer) {
  const std::string a = team_table({"seed=5"}, "seed5a");
  const std::string b = team_table({"seed=5"}, "seed5b");
  const std::string c = team_table({"seed=6"}, "seed6");
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

/// The shipped linear team play (worlds/confrontation_2v2.yaml: linear SARSA(0.7) over the team
/// features, one learner per team unless per-robot), shortened.
worlds::World linear_team(std::vector<std::string> extra) {
  std::vector<std::string> o = {"training.episodes=6", "experiment.eval_episodes=2",
                                "learning.epsilon.episodes=6"};
  o.insert(o.end(), extra.begin(), extra.end());
  return worlds::load_world(kWorlds + "confrontation_2v2.yaml", o);
}

/// The roles of the files of `dir`'s checkpoint.json.
std::vector<std::string> checkpoint_roles(const fs::path& dir) {
  std::vector<std::string> roles;
  const nlohmann::json manifest = nlohmann::json::parse(slurp(dir / "checkpoint.json"));
  for (const auto& f : manifest.at("files")) roles.push_back(f.at("role").get<std::string>());
  std::sort(roles.begin(), roles.end());
  return roles;
}

TEST(LinearTeamPlay, StopRequestCheckpointsTheWeightsAndResumeIsByteIdentical) {
  // Linear team runs used to refuse --resume (their checkpoint held no weights). Shared (one
  // learner per team: w0) and per-robot (one per home robot: w0, w1), stopped after episode 1,
  // 3 and 5 (a curve point falls at every episode here, so the restored curve is tested too).
  for (const std::string learners : {"shared", "per-robot"}) {
    const std::vector<std::string> set = {"experiment.learners=" + learners};
    TrainJob plain;
    plain.out = fresh("linear_team_whole_" + learners);
    train_world(linear_team(set), plain);
    const std::vector<std::string> weights =
        learners == "shared"
            ? std::vector<std::string>{"weights_robot0.lweights"}
            : std::vector<std::string>{"weights_robot0.lweights", "weights_robot1.lweights"};
    for (const auto& w : weights) EXPECT_TRUE(fs::exists(plain.out / w)) << learners << " " << w;
    for (const int stop_at : {1, 3, 5}) {
      const std::string tag = learners + "_" + std::to_string(stop_at);
      TrainJob stopped;
      stopped.out = fresh("linear_team_stopped_" + tag);
      stopped.checkpoint_every = 0;  // only the stop request writes one
      int episodes_seen = 0;
      stopped.stop = [&] { return ++episodes_seen == stop_at ? SIGINT : 0; };
      EXPECT_THROW(train_world(linear_team(set), stopped), Interrupted) << tag;
      ASSERT_TRUE(fs::exists(stopped.out / "checkpoint.json")) << tag;
      const std::vector<std::string> roles = checkpoint_roles(stopped.out);
      EXPECT_EQ(std::count(roles.begin(), roles.end(), "w0"), 1) << tag;
      EXPECT_EQ(std::count(roles.begin(), roles.end(), "w1"), learners == "shared" ? 0 : 1) << tag;
      TrainJob resume;
      resume.out = stopped.out;
      resume.resume = true;
      train_world(worlds::load_world((stopped.out / "config.yaml").string(), {}), resume);
      EXPECT_EQ(files_of(plain.out), files_of(stopped.out)) << tag;
      EXPECT_EQ(stable_summary(plain.out), stable_summary(stopped.out)) << tag;
    }
  }
}

TEST(LinearTeamPlay, PeriodicCheckpointsResumeAfterARestartToTheSameFiles) {
  // Two resumes in a row (stopped at 2, resumed and stopped again at 4, resumed to the end),
  // with periodic checkpoints between: the files of the uninterrupted run.
  TrainJob plain;
  plain.out = fresh("linear_team_periodic_whole");
  train_world(linear_team({}), plain);
  TrainJob job;
  job.out = fresh("linear_team_periodic");
  job.checkpoint_every = 1;
  int seen = 0;
  job.stop = [&] { return ++seen == 2 ? SIGTERM : 0; };
  EXPECT_THROW(train_world(linear_team({}), job), Interrupted);
  TrainJob again;
  again.out = job.out;
  again.resume = true;
  seen = 0;
  again.stop = [&] { return ++seen == 2 ? SIGINT : 0; };
  const auto config = [&] { return worlds::load_world((job.out / "config.yaml").string(), {}); };
  EXPECT_THROW(train_world(config(), again), Interrupted);
  again.stop = {};
  train_world(config(), again);
  EXPECT_EQ(files_of(plain.out), files_of(job.out));
  EXPECT_EQ(stable_summary(plain.out), stable_summary(job.out));
}

TEST(LinearTeamPlay, ACheckpointWithoutItsTeamWeightsIsRefused) {
  TrainJob job;
  job.out = fresh("linear_team_no_weights");
  job.checkpoint_every = 0;
  job.stop = [] { return SIGINT; };
  EXPECT_THROW(train_world(linear_team({"experiment.learners=per-robot"}), job), Interrupted);
  // Forge a checkpoint that names only the first learner's weights: the run has two.
  nlohmann::json m = nlohmann::json::parse(slurp(job.out / "checkpoint.json"));
  nlohmann::json kept = nlohmann::json::array();
  for (const auto& f : m.at("files"))
    if (f.at("role") != "w1") kept.push_back(f);
  m["files"] = kept;
  m.erase("checksum");
  const std::string text = m.dump();
  m["checksum"] = [&] {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return std::string(buf);
  }();
  std::ofstream(job.out / "checkpoint.json") << m.dump(2);
  TrainJob resume;
  resume.out = job.out;
  resume.resume = true;
  try {
    train_world(worlds::load_world((job.out / "config.yaml").string(), {}), resume);
    FAIL() << "a checkpoint without w1 was resumed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("weights of 1 linear team learners, the run has 2"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(job.out / "summary.json"));
}

TEST(LinearTeamPlay, SameSeedSameBytesDifferentSeedsDiffer) {
  std::vector<std::map<std::string, std::string>> runs;
  for (const std::string seed : {"5", "5", "6"}) {
    TrainJob job;
    job.out = fresh("linear_team_seed_" + std::to_string(runs.size()));
    train_world(linear_team({"seed=" + seed}), job);
    runs.push_back(files_of(job.out));
  }
  EXPECT_EQ(runs[0], runs[1]);
  EXPECT_NE(runs[0].at("metrics.csv"), runs[2].at("metrics.csv"));
  EXPECT_NE(runs[0].at("weights_robot0.lweights"), runs[2].at("weights_robot0.lweights"));
}

/// The message of the ConfigError that loading `world` with `overrides` throws ("" if none).
std::string refusal(const std::string& world, const std::vector<std::string>& overrides) {
  try {
    worlds::load_world(kWorlds + world, overrides);
  } catch (const worlds::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(KeyUse, KeysWithoutEffectAreRefusedWithTheirPlace) {
  // Accepted and dropped by team play before: now refused where they cannot take effect.
  EXPECT_NE(refusal("confrontation_2v2.yaml", {"learning.entities=3"})
                .find("learning.entities: not used by kind 'confrontation'"),
            std::string::npos);
  EXPECT_NE(refusal("ball_finding_402.yaml", {"learning.entities=3"})
                .find("learning.entities: not used by learning.algo 'sarsa'"),
            std::string::npos);
  EXPECT_NE(refusal("ball_finding_402.yaml", {"learning.beta=0.5"}).find("--set:1:"),
            std::string::npos);
  EXPECT_NE(refusal("confrontation_2v2.yaml", {"experiment.opponent.algo=sarsa"})
                .find("not used by a scripted opponent"),
            std::string::npos);
  EXPECT_NE(refusal("confrontation_2v2_tabular.yaml",
                    {"experiment.opponent.kind=learning", "experiment.opponent.skill=0.7"})
                .find("experiment.opponent.skill: not used by a learning opponent"),
            std::string::npos);
  EXPECT_NE(refusal("gridworld/cliff.yaml", {"field.length=3"}).find("a gridworld has no physics"),
            std::string::npos);
  // ... and accepted where they do.
  EXPECT_EQ(refusal("ball_finding_402.yaml",
                    {"learning.algo=optimized-sarsa", "learning.entities=3", "learning.beta=0.5"}),
            "");
  EXPECT_EQ(refusal("confrontation_2v2_tabular.yaml",
                    {"experiment.opponent.kind=learning",
                     "experiment.opponent.algo=optimized-sarsa", "learning.beta=0.5"}),
            "");
  for (const char* w :
       {"ball_finding_402.yaml", "ball_finding_1602.yaml", "shoot_vs_keeper.yaml",
        "confrontation_2v2.yaml", "confrontation_2v2_tabular.yaml", "confrontation_3v3.yaml",
        "gridworld/cliff.yaml", "gridworld/windy.yaml", "msrs_field.yaml"})
    EXPECT_EQ(refusal(w, {}), "") << w;
}

}  // namespace
}  // namespace pitch::runs

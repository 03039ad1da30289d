// `pitch sweep`: strict sweep files, identical results for any --jobs and under MPI, resume.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_runner.h"

namespace pitch::testing {
namespace {

namespace fs = std::filesystem;

const std::string kWorld = std::string(PITCH_SOURCE_DIR) + "/worlds/ball_finding_402.yaml";

/// A small sweep: 2 algorithms x 2 seeds, 12 episodes, sparse tables.
std::string small_sweep() {
  return "name: t\nworld: " + kWorld +
         "\nset: {training.episodes: 12, learning.table: sparse}\n"
         "vary:\n  algo:\n    key: learning.algo\n    values: [sarsa, optimized-sarsa]\n"
         "seeds: [1, 2]\n";
}

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

/// Every job's metrics.csv and summary.json figures that do not depend on the clock.
std::string results(const fs::path& sweep) {
  const auto index = nlohmann::json::parse(slurp(sweep / "index.json"));
  std::string all;
  for (const auto& job : index["jobs"]) {
    const fs::path run = sweep / job["dir"].get<std::string>();
    auto summary = nlohmann::json::parse(slurp(run / "summary.json"));
    for (const char* k : {"wall_seconds", "decisions_per_second", "physics_seconds"})
      summary.erase(k);
    all += job["id"].get<std::string>() + " " + job["status"].get<std::string>() + "\n" +
           slurp(run / "metrics.csv") + summary.dump() + "\n" + slurp(run / "q.qtable");
  }
  return all;
}

TEST(SweepCli, RejectsBadSweepFilesWithFileLineColumn) {
  TempDir tmp("sweep_errors");
  struct Case {
    std::string text, expect;
  } cases[] = {
      {"world: " + kWorld +
           "\nseeds: [1]\nvary:\n  algo:\n    key: learning.algo\n"
           "    values: [sarsa, nonsense]\n",
       "bad.yaml:6:"},
      {"world: " + kWorld + "\nseeds: [1, 1]\n", "bad.yaml:2:"},
      {"world: " + kWorld + "\nseeds: [1]\nsed: 3\n", "bad.yaml:3:"},
      {"world: nowhere.yaml\nseeds: [1]\n", "bad.yaml:1:8: world: no such world file"},
      {"world: " + kWorld + "\n", "seeds"},
      {"world: " + kWorld + "\nseeds: [1]\nset: {learning.alpha: -4}\n", "bad.yaml:3:"},
      {"world: " + kWorld +
           "\nseeds: [1]\nvary:\n  a:\n    values: {\"x/y\": {training.episodes: 2}}\n",
       "bad.yaml:5:"},
      {"world: [unclosed\n", "bad.yaml:"},
  };
  for (const auto& c : cases) {
    const fs::path f = write(tmp.path(), "bad.yaml", c.text);
    const CommandResult r =
        run_pitch("sweep " + f.string() + " --out " + (tmp.path() / "o").string());
    EXPECT_EQ(r.exit_code, 2) << c.text << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.text << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(tmp.path() / "o"));
  }
}

// Declared questions (issue 23): each bad one is a located error (file:line:col: key path),
// exit 2, one line, nothing written -- the structure when the file is read, the figure against
// the kind's registry before the first job.
TEST(SweepCli, RejectsBadQuestionsWithFileLineColumnAndKeyPath) {
  TempDir tmp("sweep_questions");
  const std::string head = "world: " + kWorld +
                           "\nseeds: [1]\nvary:\n  algo:\n    key: learning.algo\n"
                           "    values: [sarsa, optimized-sarsa]\n  areas:\n    values:\n"
                           "      \"402\": {}\n      \"100\": {experiment.grid.cols: 10}\n"
                           "questions:\n";
  struct Case {
    std::string question, expect;
  } cases[] = {
      {"  - {figure: nonsense, factor: algo, axis: per-episode}\n",
       "bad.yaml:12:14: questions.0.figure: 'nonsense' is not a figure ball_finding runs"},
      {"  - {figure: converged_episode, factor: seed, axis: per-episode}\n",
       "bad.yaml:12:41: questions.0.factor: 'seed' is not a factor this sweep varies"},
      {"  - {figure: wall_seconds, factor: algo, axis: per-episode}\n",
       "questions.0.figure: wall_seconds measures the machine"},
      {"  - {figure: seconds_to_convergence, factor: algo, axis: per-episode}\n",
       "questions.0.figure: seconds_to_convergence measures the machine"},
      {"  - {figure: converged_episode, factor: algo, axis: per-environment-step}\n",
       "questions.0.axis: converged_episode counts episodes"},
      {"  - {figure: decisions_to_convergence, factor: algo, axis: per-episode}\n",
       "questions.0.axis: decisions_to_convergence counts environment steps"},
      {"  - {figure: final steps, factor: algo, axis: per-environment-step}\n",
       "questions.0.axis: final steps is measured after equal training episodes"},
      {"  - {figure: converged_episode, factor: algo, axis: sideways}\n", "questions.0.axis"},
      {"  - {figure: converged_episode, factor: algo, axis: per-episode, direction: higher}\n",
       "questions.0.direction"},
      {"  - {figure: converged_episode, factor: algo, axis: per-episode, against: q-learning}\n",
       "questions.0.against: 'q-learning' is not a level of algo"},
      {"  - {figure: converged_episode, factor: algo, axis: per-episode, at: {areas: \"7\"}}\n",
       "questions.0.at.areas"},
      {"  - {figure: converged_episode, factor: algo, axis: per-episode, at: {algo: sarsa}}\n",
       "questions.0.at.algo"},
      {"  - {figure: converged_episode, factor: algo, axis: per-episode, colour: red}\n",
       "questions.0"},
      {"  - {figure: converged_episode, factor: algo, axis: per-episode}\n"
       "  - {figure: converged_episode, factor: algo, axis: per-episode}\n",
       "bad.yaml:13:5: questions.1: asks the same question as questions.0"},
      {"  - {factor: algo, axis: per-episode}\n", "questions.0"},
  };
  for (const auto& c : cases) {
    const fs::path f = write(tmp.path(), "bad.yaml", head + c.question);
    const CommandResult r =
        run_pitch("sweep " + f.string() + " --out " + (tmp.path() / "o").string());
    EXPECT_EQ(r.exit_code, 2) << c.question << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.question << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(tmp.path() / "o"));
  }
  // A good question goes into the sweep's index, its direction from the registry.
  const fs::path good =
      write(tmp.path(), "good.yaml",
            head +
                "  - {figure: converged_episode, factor: algo, axis: per-episode, at: {areas: "
                "\"402\"}}\n");
  std::ofstream(good, std::ios::app) << "set: {training.episodes: 2, learning.table: sparse}\n";
  const CommandResult ok =
      run_pitch("sweep " + good.string() + " --quiet --out " + (tmp.path() / "g").string());
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const auto index = nlohmann::json::parse(slurp(tmp.path() / "g" / "index.json"));
  ASSERT_EQ(index["questions"].size(), 1u);
  EXPECT_EQ(index["questions"][0]["figure"], "converged_episode");
  EXPECT_EQ(index["questions"][0]["at"]["areas"], "402");
  EXPECT_EQ(index["questions"][0]["lower_is_better"], true);
}

TEST(SweepCli, ReproduceRefusesABadQuestionBeforeWritingAnything) {
  TempDir tmp("reproduce_bad_question");
  const fs::path sweeps = tmp.path() / "sweeps";
  fs::create_directories(sweeps);
  write(sweeps, "ball_finding.yaml", small_sweep());
  write(sweeps, "shoot_vs_keeper.yaml",
        small_sweep() +
            "questions:\n  - {figure: goal_rate_greedy, factor: algo, axis: "
            "per-episode}\n");
  const fs::path out = tmp.path() / "out";
  const CommandResult r =
      run_pitch("reproduce --quiet --sweeps " + sweeps.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("shoot_vs_keeper.yaml:10:14:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("questions.0.figure"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "nothing may be written before every sweep is checked";
}

TEST(SweepCli, OneAndTwoJobsGiveIdenticalResults) {
  TempDir tmp("sweep_jobs");
  const fs::path f = write(tmp.path(), "s.yaml", small_sweep());
  ASSERT_EQ(
      run_pitch("sweep " + f.string() + " --quiet --jobs 1 --out " + (tmp.path() / "a").string())
          .exit_code,
      0);
  ASSERT_EQ(
      run_pitch("sweep " + f.string() + " --quiet --jobs 2 --out " + (tmp.path() / "b").string())
          .exit_code,
      0);
  EXPECT_EQ(results(tmp.path() / "a"), results(tmp.path() / "b"));
  const auto index = nlohmann::json::parse(slurp(tmp.path() / "a" / "index.json"));
  ASSERT_EQ(index["jobs"].size(), 4u);
  EXPECT_EQ(index["jobs"][0]["id"], "sarsa_s1");
  EXPECT_EQ(index["jobs"][3]["id"], "optimized-sarsa_s2");
  EXPECT_EQ(index["jobs"][3]["summary"]["algo"], "optimized-sarsa");
  const std::string csv = slurp(tmp.path() / "a" / "index.csv");
  EXPECT_EQ(csv.rfind("job,config,algo,seed,status,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
}

TEST(SweepCli, ResumeSkipsFinishedJobsAndRedoesTheRest) {
  TempDir tmp("sweep_resume");
  const fs::path f = write(tmp.path(), "s.yaml", small_sweep());
  const fs::path out = tmp.path() / "out";
  ASSERT_EQ(run_pitch("sweep " + f.string() + " --quiet --out " + out.string()).exit_code, 0);
  const std::string before = results(out);
  // An interrupted job: no summary.json, a half-written metrics file.
  fs::remove(out / "runs" / "sarsa_s2" / "summary.json");
  std::ofstream(out / "runs" / "sarsa_s2" / "metrics.csv") << "episode,ste";
  const auto kept = fs::last_write_time(out / "runs" / "sarsa_s1" / "summary.json");
  const CommandResult again = run_pitch("sweep " + f.string() + " --out " + out.string());
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
  const CommandResult r = run_pitch("sweep " + f.string() + " --resume --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1 ran, 3 already finished"), std::string::npos) << r.out;
  EXPECT_EQ(fs::last_write_time(out / "runs" / "sarsa_s1" / "summary.json"), kept);
  EXPECT_EQ(results(out), before);
  // Another sweep in the same directory is refused.
  const fs::path g = write(tmp.path(), "g.yaml", "name: other\n" + small_sweep().substr(8));
  EXPECT_EQ(run_pitch("sweep " + g.string() + " --resume --out " + out.string()).exit_code, 2);
}

TEST(SweepCli, ResumeRerunsEveryJobThatIsNotVerifiablyComplete) {
  TempDir tmp("sweep_verify");
  const fs::path f = write(tmp.path(), "s.yaml", small_sweep());
  const fs::path out = tmp.path() / "out";
  ASSERT_EQ(run_pitch("sweep " + f.string() + " --quiet --out " + out.string()).exit_code, 0);
  const std::string before = results(out);
  // summary.json present but corrupt (a string where a number belongs); metrics.csv of another
  // job cut to its header: both jobs must be rerun, not skipped.
  const fs::path s2 = out / "runs" / "sarsa_s2" / "summary.json";
  auto summary = nlohmann::json::parse(slurp(s2));
  summary["episodes"] = "twelve";
  std::ofstream(s2) << summary.dump();
  const fs::path m1 = out / "runs" / "optimized-sarsa_s1" / "metrics.csv";
  const std::string metrics = slurp(m1);
  std::ofstream(m1) << metrics.substr(0, metrics.find('\n') + 1);
  const CommandResult r = run_pitch("sweep " + f.string() + " --resume --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 ran, 2 already finished, 0 failed"), std::string::npos) << r.out;
  const auto index = nlohmann::json::parse(slurp(out / "index.json"));
  for (const auto& job : index["jobs"]) EXPECT_EQ(job["status"], "done") << job.dump();
  EXPECT_EQ(results(out), before);
  // The sweep directory is pitch's by its own manifest; a user's directory is refused.
  EXPECT_NE(slurp(out / "manifest.json").find("\"sweep\""), std::string::npos);
  fs::create_directories(tmp.path() / "mine");
  std::ofstream(tmp.path() / "mine" / "manifest.json") << "{}";
  const CommandResult mine =
      run_pitch("sweep " + f.string() + " --quiet --out " + (tmp.path() / "mine").string());
  EXPECT_EQ(mine.exit_code, 2) << mine.err;
  EXPECT_NE(mine.err.find("not a pitch sweep directory"), std::string::npos) << mine.err;
}

TEST(SweepCli, ReproduceChecksEverySweepBeforeWritingAnything) {
  TempDir tmp("reproduce_bad");
  const fs::path sweeps = tmp.path() / "sweeps";
  fs::create_directories(sweeps);
  write(sweeps, "ball_finding.yaml", small_sweep());
  write(sweeps, "shoot_vs_keeper.yaml", "name: k\nworld: " + kWorld + "\nseeds: [1, x]\n");
  const fs::path out = tmp.path() / "out";
  const CommandResult r =
      run_pitch("reproduce --quiet --sweeps " + sweeps.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("shoot_vs_keeper.yaml:3"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "nothing may be written before every sweep is checked";
}

TEST(SweepCli, MpiRunMatchesLocalRun) {
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  TempDir tmp("sweep_mpi");
  const fs::path f = write(tmp.path(), "s.yaml", small_sweep());
  ASSERT_EQ(run_pitch("sweep " + f.string() + " --quiet --out " + (tmp.path() / "local").string())
                .exit_code,
            0);
  const std::string cmd =
      "cd " + tmp.path().string() +
      // OpenMPI keeps allocations of its unloaded plugins to process exit; their stacks cannot
      // be attributed, so leak checking is off for the ranks (in sanitizer builds only).
      " && ASAN_OPTIONS=detect_leaks=0 mpirun --allow-run-as-root --oversubscribe -x ASAN_OPTIONS"
      " -n 2 " PITCH_BINARY " sweep " +
      f.string() + " --out " + (tmp.path() / "mpi").string() + " > mpi.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(tmp.path() / "mpi.log");
  EXPECT_EQ(results(tmp.path() / "local"), results(tmp.path() / "mpi"));
#ifdef PITCH_TEST_MPI
  EXPECT_NE(slurp(tmp.path() / "mpi.log").find("2 ranks"), std::string::npos)
      << slurp(tmp.path() / "mpi.log");
#endif
}

}  // namespace
}  // namespace pitch::testing

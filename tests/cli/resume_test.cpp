// Crash-safe training: a run killed (SIGKILL) at random moments and resumed each time, or
// stopped by SIGINT / SIGTERM, finishes byte-identical to the same run never interrupted; a
// full or read-only disk fails with a clear error and keeps the last good checkpoint.
#include <fcntl.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include "cli_runner.h"

namespace pitch::testing {
namespace {

namespace fs = std::filesystem;
const std::string kSource = PITCH_SOURCE_DIR;
const std::string kBall = kSource + "/worlds/ball_finding_402.yaml";

/// A pitch process started in the background (stdout and stderr to files).
class Child {
 public:
  Child(const std::vector<std::string>& args, const fs::path& log) {
    pid_ = ::fork();
    if (pid_ == 0) {
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      std::vector<char*> argv;
      static std::string binary = PITCH_BINARY;
      argv.push_back(binary.data());
      std::vector<std::string> copy = args;
      for (auto& a : copy) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(PITCH_BINARY, argv.data());
      ::_exit(127);
    }
  }
  /// Sends `sig` (ignored when the process is gone already).
  void signal(int sig) const { ::kill(pid_, sig); }
  /// Whether the process has not exited yet (it is reaped only by wait()).
  bool running() const {
    siginfo_t info{};
    return ::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
           info.si_pid == 0;
  }
  /// Polls until the process catches `sig` (/proc/PID/status SigCgt) or exits.
  void wait_for_handler(int sig) const {
    while (running()) {
      std::ifstream in("/proc/" + std::to_string(pid_) + "/status");
      for (std::string line; std::getline(in, line);)
        if (line.rfind("SigCgt:", 0) == 0 &&
            (std::stoull(line.substr(7), nullptr, 16) >> (sig - 1) & 1))
          return;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  /// Waits; the exit code, or 128 + signal when killed.
  int wait() const {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

 private:
  pid_t pid_ = -1;
};

std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

/// Polls (no time limit: ctest's timeout is the limit) until `path` exists or `child` exits.
void wait_for_file(const Child& child, const fs::path& path) {
  while (!fs::exists(path) && child.running())
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
}

/// summary.json without its wall-clock figures.
nlohmann::json summary_without_wall(const fs::path& run) {
  nlohmann::json j = nlohmann::json::parse(slurp(run / "summary.json"));
  j.erase("wall_seconds");
  j.erase("decisions_per_second");
  return j;
}

std::set<std::string> files_of(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    names.insert(fs::relative(e.path(), dir).string());
  return names;
}

/// `run` is finished and byte-identical to `reference` (every file but manifest.json, whose
/// command line differs, and summary.json's wall-clock figures); no checkpoint is left.
void expect_same_run(const fs::path& reference, const fs::path& run) {
  ASSERT_TRUE(fs::exists(run / "summary.json"));
  EXPECT_EQ(files_of(reference), files_of(run));
  for (const std::string& name : files_of(reference)) {
    if (name == "manifest.json" || name == "summary.json" || fs::is_directory(reference / name))
      continue;
    EXPECT_TRUE(slurp(reference / name) == slurp(run / name)) << name << " differs";
  }
  EXPECT_EQ(summary_without_wall(reference), summary_without_wall(run));
  EXPECT_FALSE(fs::exists(run / "checkpoint.json"));
}

/// The seed of the kill times: PITCH_TEST_SEED when set (other seeds, or a failure to replay),
/// else a fixed one, so that every run of the suite kills at the same drawn moments.
unsigned kill_seed() {
  if (const char* env = std::getenv("PITCH_TEST_SEED"))
    return static_cast<unsigned>(std::stoul(env));
  return 20261215u;
}

TEST(Resume, RandomSigkillsThenResumeFinishIdentically) {
  TempDir tmp("resume_kill");
  // Four entities sharing experience with 1/n step sizes: every table and visit count matters.
  const std::string train = "train " + kBall +
                            " --algo optimized-sarsa --set learning.alpha=visits --episodes 120"
                            " --seed 5 --record-episodes 1,30,77,last --quiet --out ";
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(run_pitch(train + (tmp.path() / "ref").string()).exit_code, 0);
  const auto ref_us = std::chrono::duration_cast<std::chrono::microseconds>(
                          std::chrono::steady_clock::now() - start)
                          .count();

  const unsigned seed = kill_seed();
  std::cout << "resume test: kill-time seed " << seed << " (replay with PITCH_TEST_SEED=" << seed
            << ")\n";
  SCOPED_TRACE("kill-time seed " + std::to_string(seed) + " (PITCH_TEST_SEED)");
  std::mt19937 rng(seed);
  // Rounds 0 and 1 kill in the start-up window on purpose (the first milliseconds: the run
  // directory being created, its mark, config.yaml, the first checkpoint); later rounds
  // spread over about one uninterrupted run's time, landing in episodes and checkpoint writes.
  std::uniform_int_distribution<long> startup(0, 3000);
  std::uniform_int_distribution<long> delay(0, ref_us + ref_us / 4);
  const fs::path run = tmp.path() / "run";
  const std::string first = train + run.string() + " --checkpoint-every 7";
  const std::string resume_args = "train --resume " + run.string() + " --quiet";
  int kills = 0, resumes = 0, restarts = 0;
  for (int round = 0; round < 8; ++round) {
    const bool resume = fs::exists(run / "checkpoint.json");
    resumes += resume;
    restarts += !resume && round > 0;
    Child child(words(resume ? resume_args : first), tmp.path() / "log.txt");
    const bool ensure = round >= 6 && resumes == 0;
    if (ensure) {
      // No kill has left a checkpoint yet: make sure one does (the first one is written at
      // once), so that the resume path is exercised whatever the seed.
      wait_for_file(child, run / "checkpoint.json");
    }
    std::this_thread::sleep_for(
        std::chrono::microseconds(round < 2 || ensure ? startup(rng) : delay(rng)));
    child.signal(SIGKILL);
    const int code = child.wait();
    if (code == 0) {
      if (resumes > 0) break;  // finished before the kill
      continue;                // finished without a resume yet: go on (the run restarts)
    }
    ASSERT_EQ(code, 128 + SIGKILL) << "round " << round << ": " << slurp(tmp.path() / "log.txt");
    ++kills;
    // Never a corrupt file: a checkpoint that exists is complete (resume verifies hashes).
  }
  if (!fs::exists(run / "summary.json") || fs::exists(run / "checkpoint.json")) {
    const bool resume = fs::exists(run / "checkpoint.json");
    resumes += resume;
    const CommandResult r = run_pitch(resume ? resume_args : first);  // or killed before it
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  std::cout << "resume test: " << kills << " kills, " << resumes << " resumes, " << restarts
            << " restarts with the same --out\n";
  EXPECT_GE(resumes, 1) << "the test must exercise pitch train --resume";
  expect_same_run(tmp.path() / "ref", run);
}

TEST(Resume, SigintAndSigtermCheckpointThenExit130And143) {
  TempDir tmp("resume_signal");
  const std::string train =
      "train " + kBall + " --episodes 2500 --seed 9 --record-episodes none --quiet --out ";
  ASSERT_EQ(run_pitch(train + (tmp.path() / "ref").string()).exit_code, 0);

  const fs::path run = tmp.path() / "run";
  const fs::path log = tmp.path() / "log.txt";
  // No periodic checkpoints: the signal alone writes one.
  Child first(words(train + run.string()), log);
  first.wait_for_handler(SIGINT);
  first.signal(SIGINT);
  const int code = first.wait();
  if (code == 0) GTEST_SKIP() << "training finished before SIGINT arrived";
  ASSERT_EQ(code, 130) << slurp(log);
  EXPECT_NE(slurp(log).find("stopped by SIGINT after episode"), std::string::npos) << slurp(log);
  EXPECT_NE(slurp(log).find("pitch train --resume"), std::string::npos);
  ASSERT_TRUE(fs::exists(run / "checkpoint.json"));
  const auto at_sigint =
      nlohmann::json::parse(slurp(run / "checkpoint.json")).at("episode").get<int>();
  EXPECT_GT(at_sigint, 0);

  Child second(words("train --resume " + run.string() + " --quiet"), log);
  second.wait_for_handler(SIGTERM);
  second.signal(SIGTERM);
  const int code2 = second.wait();
  if (code2 != 0) {
    ASSERT_EQ(code2, 143) << slurp(log);
    EXPECT_NE(slurp(log).find("stopped by SIGTERM"), std::string::npos) << slurp(log);
    const CommandResult r = run_pitch("train --resume " + run.string() + " --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  expect_same_run(tmp.path() / "ref", run);
  // A finished run has nothing to resume.
  const CommandResult again = run_pitch("train --resume " + run.string());
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("the run is finished"), std::string::npos) << again.err;
}

TEST(Resume, SigtermAndSigintStopALongPlacementsEvaluation) {
  TempDir tmp("eval_signal");
  const fs::path run = tmp.path() / "run";
  ASSERT_EQ(run_pitch("train " + kBall + " --episodes 3 --record-episodes none --quiet --out " +
                      run.string())
                .exit_code,
            0);
  for (const int sig : {SIGTERM, SIGINT}) {
    const fs::path out = tmp.path() / ("ev" + std::to_string(sig));
    const fs::path log = tmp.path() / "eval_log.txt";
    // 100,000 placements take minutes: the handlers are installed when the placements begin.
    Child child({"eval", run.string(), "--placements", "100000", "--quiet", "--out", out.string()},
                log);
    child.wait_for_handler(sig);
    child.signal(sig);
    EXPECT_EQ(child.wait(), 128 + sig) << slurp(log);
    EXPECT_NE(slurp(log).find(sig == SIGTERM ? "stopped by SIGTERM" : "stopped by SIGINT"),
              std::string::npos)
        << slurp(log);
    EXPECT_FALSE(fs::exists(out / "eval.json")) << "an evaluation stopped early wrote results";
  }
}

TEST(Resume, SigtermDuringTrainsFinalPlacementsEvaluationStopsWithACheckpoint) {
  // `train --placements K` evaluates K placements after the last episode: a signal there stops
  // the evaluation, writes no summary.json and checkpoints the trained run, which --resume
  // takes up again (only the evaluation is left to do).
  TempDir tmp("train_eval_signal");
  const fs::path run = tmp.path() / "run";
  const fs::path log = tmp.path() / "log.txt";
  Child child(words("train " + kBall +
                    " --episodes 3 --record-episodes none --placements 100000 --quiet --out " +
                    run.string()),
              log);
  wait_for_file(child, run / "metrics.csv");  // written after the last episode
  child.signal(SIGTERM);
  ASSERT_EQ(child.wait(), 143) << slurp(log);
  EXPECT_NE(slurp(log).find("stopped by SIGTERM during the final evaluation (100000 "
                            "placements) after episode 3"),
            std::string::npos)
      << slurp(log);
  EXPECT_NE(slurp(log).find("pitch train --resume " + run.string()), std::string::npos);
  EXPECT_FALSE(fs::exists(run / "summary.json")) << "a stopped evaluation wrote the summary";
  ASSERT_TRUE(fs::exists(run / "checkpoint.json"));
  EXPECT_EQ(nlohmann::json::parse(slurp(run / "checkpoint.json")).at("episode").get<int>(), 3);
  // config.yaml records the placements (the world key --placements stands for).
  EXPECT_NE(slurp(run / "config.yaml").find("placements: 100000"), std::string::npos)
      << slurp(run / "config.yaml");
  EXPECT_EQ(run_pitch("eval " + run.string() + " --quiet").exit_code, 2);
  // The resume goes straight to the evaluation; SIGINT stops it the same way.
  Child again(words("train --resume " + run.string() + " --quiet"), log);
  again.wait_for_handler(SIGINT);
  again.signal(SIGINT);
  ASSERT_EQ(again.wait(), 130) << slurp(log);
  EXPECT_NE(slurp(log).find("stopped by SIGINT during the final evaluation"), std::string::npos)
      << slurp(log);
  EXPECT_FALSE(fs::exists(run / "summary.json"));
  EXPECT_TRUE(fs::exists(run / "checkpoint.json"));
}

TEST(Resume, ASarsaLambdaRunStoppedBySigintResumesToTheSameFiles) {
  // The unit-tile learner's weights are checkpointed (beside the table they are copied into):
  // the resumed run equals the uninterrupted one byte for byte.
  TempDir tmp("resume_sarsa_lambda");
  const std::string train = "train " + kBall +
                            " --episodes 1500 --seed 3 --record-episodes none --quiet --set "
                            "learning.algo=sarsa-lambda --set learning.lambda=0.5 --out ";
  ASSERT_EQ(run_pitch(train + (tmp.path() / "ref").string()).exit_code, 0);
  const fs::path run = tmp.path() / "run";
  const fs::path log = tmp.path() / "log.txt";
  Child child(words(train + run.string()), log);
  child.wait_for_handler(SIGINT);
  child.signal(SIGINT);
  const int code = child.wait();
  if (code == 0) GTEST_SKIP() << "training finished before SIGINT arrived";
  ASSERT_EQ(code, 130) << slurp(log);
  EXPECT_NE(slurp(log).find("checkpoint written"), std::string::npos) << slurp(log);
  ASSERT_TRUE(fs::exists(run / "checkpoint.json"));
  const nlohmann::json manifest = nlohmann::json::parse(slurp(run / "checkpoint.json"));
  int weights = 0;
  for (const auto& f : manifest.at("files")) weights += f.at("role") == "weights";
  EXPECT_EQ(weights, 1);
  const CommandResult r = run_pitch("train --resume " + run.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_run(tmp.path() / "ref", run);
}

/// checkpoint.json's /checksum as pitch computes it: FNV-1a 64 (hex) of the compact dump
/// without /checksum. Lets a test forge a "consistent" hostile checkpoint.
std::string checksum_of(nlohmann::json j) {
  j.erase("checksum");
  const std::string text = j.dump();
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

TEST(Resume, ACorruptOrHostileCheckpointIsALocatedRefusal) {
  TempDir tmp("resume_corrupt");
  const std::string train =
      "train " + kBall + " --episodes 400 --seed 4 --record-episodes none --quiet --out ";
  const fs::path made = tmp.path() / "made";
  Child child(words(train + made.string() + " --checkpoint-every 5"), tmp.path() / "log.txt");
  wait_for_file(child, made / "checkpoint.json");
  child.signal(SIGKILL);
  child.wait();
  ASSERT_TRUE(fs::exists(made / "checkpoint.json"));
  const nlohmann::json good = nlohmann::json::parse(slurp(made / "checkpoint.json"));
  ASSERT_EQ(good.at("checksum"), checksum_of(good));

  struct Case {
    std::string name;
    std::function<void(std::string&, nlohmann::json&)> edit;  // text edits, or JSON + checksum
    std::string needle;
  };
  const std::vector<Case> cases = {
      {"one digit of the episode",
       [](std::string& text, nlohmann::json&) {
         const auto at = text.find("\"episode\": ");
         char& d = text[at + 11];
         d = d == '9' ? '8' : static_cast<char>(d + 1);
       },
       "checkpoint.json: /checksum: "},
      {"one digit of an RNG state",
       [](std::string& text, nlohmann::json&) {
         const auto at = text.find("\"rngs\": [[\"") + 11;
         text[at] = text[at] == '0' ? '1' : '0';
       },
       "checkpoint.json: /checksum: "},
      {"no checksum", [](std::string&, nlohmann::json& j) { j.erase("checksum"); },
       "/checksum: missing"},
      {"a huge entity count",
       [](std::string&, nlohmann::json& j) {
         const nlohmann::json one = j["rngs"][0];
         j["rngs"] = nlohmann::json::array();
         for (int i = 0; i < 100000; ++i) j["rngs"].push_back(one);
         j["checksum"] = checksum_of(j);
       },
       "/rngs: 100000 entities, over the limit"},
      {"a huge placement count",
       [](std::string&, nlohmann::json& j) {
         j["options"]["placements"] = 2000000000;
         j["checksum"] = checksum_of(j);
       },
       "/options/placements: 2000000000 is over the limit"},
      {"a bad role",
       [](std::string&, nlohmann::json& j) {
         j["files"][0]["role"] = "qx";
         j["checksum"] = checksum_of(j);
       },
       "/files/0/role: 'qx'"},
      {"a bad RNG hex",
       [](std::string&, nlohmann::json& j) {
         j["rngs"][0][0] = "zz";
         j["checksum"] = checksum_of(j);
       },
       "/rngs/0/0: 'zz' is not 16 hex digits"},
      {"an episode past the run's",
       [](std::string&, nlohmann::json& j) {
         j["episode"] = 5000;
         j["checksum"] = checksum_of(j);
       },
       "/episode: 5000 is over the limit 400"},
      {"the previous format version", [](std::string&, nlohmann::json& j) { j["version"] = 1; },
       "/version: checkpoint version 1"},
  };
  int n = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path run = tmp.path() / ("c" + std::to_string(n++));
    fs::copy(made, run, fs::copy_options::recursive);
    std::string text = slurp(run / "checkpoint.json");
    nlohmann::json j = good;
    c.edit(text, j);
    if (j != good) text = j.dump(2);
    std::ofstream(run / "checkpoint.json") << text;
    const CommandResult r = run_pitch("train --resume " + run.string() + " --quiet");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(run / "summary.json"));
  }
  // The untouched checkpoint resumes.
  const CommandResult ok = run_pitch("train --resume " + made.string() + " --quiet");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

/// A small tmpfs, unmounted by the destructor; mounted() is false where mount is not allowed.
class Tmpfs {
 public:
  Tmpfs(const fs::path& at, const std::string& size) : at_(at) {
    fs::create_directories(at);
    mounted_ =
        std::system(("mount -t tmpfs -o size=" + size + " tmpfs '" + at.string() + "' 2>/dev/null")
                        .c_str()) == 0;
  }
  ~Tmpfs() {
    if (mounted_) (void)std::system(("umount -l '" + at_.string() + "'").c_str());
  }
  bool mounted() const { return mounted_; }
  bool remount(const std::string& mode) const {
    return std::system(("mount -o remount," + mode + " '" + at_.string() + "'").c_str()) == 0;
  }

 private:
  fs::path at_;
  bool mounted_ = false;
};

TEST(Resume, FullOrReadOnlyDiskKeepsTheLastGoodCheckpoint) {
  TempDir tmp("resume_disk");
  const std::string train =
      "train " + kBall + " --episodes 60 --seed 4 --record-episodes none --quiet --out ";
  ASSERT_EQ(run_pitch(train + (tmp.path() / "ref").string()).exit_code, 0);

  // A run with a checkpoint: killed once its first checkpoint (episode 0) is in place.
  const fs::path made = tmp.path() / "made";
  Child child(words(train + made.string() + " --checkpoint-every 20"), tmp.path() / "log.txt");
  wait_for_file(child, made / "checkpoint.json");
  child.signal(SIGKILL);
  child.wait();
  ASSERT_TRUE(fs::exists(made / "checkpoint.json"));

  Tmpfs disk(tmp.path() / "disk", "24m");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
  const fs::path run = tmp.path() / "disk" / "run";
  fs::copy(made, run, fs::copy_options::recursive);
  const std::string before = slurp(run / "checkpoint.json");
  const std::string resume = "train --resume " + run.string() + " --quiet";

  // Full disk: leave less room than one table.
  struct statvfs st {};
  ASSERT_EQ(::statvfs(run.c_str(), &st), 0);
  const auto free_bytes = static_cast<std::uint64_t>(st.f_bavail) * st.f_frsize;
  {
    std::ofstream filler(tmp.path() / "disk" / "filler", std::ios::binary);
    const std::string block(1 << 16, 'x');
    for (std::uint64_t n = 0; n + (1 << 16) + (1 << 20) < free_bytes; n += block.size())
      filler << block;
  }
  CommandResult r = run_pitch(resume);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the previous checkpoint is kept"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(run / "checkpoint.json"), before);
  fs::remove(tmp.path() / "disk" / "filler");

  // Read-only file system.
  ASSERT_TRUE(disk.remount("ro"));
  r = run_pitch(resume);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(run / "checkpoint.json"), before);
  ASSERT_TRUE(disk.remount("rw"));

  // The kept checkpoint still resumes to the uninterrupted result.
  r = run_pitch(resume);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_run(tmp.path() / "ref", run);
}

}  // namespace
}  // namespace pitch::testing

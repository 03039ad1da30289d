// The one atomic file writer: writes and replaces, and every failure (no directory, a refused
// write, a refused rename, an abandoned stream) throws naming the file, keeps the old content
// and leaves no temporary file. No test relies on permissions (tests may run as root).
#include "learning/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace pitch::learning {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pitch_atomic_file_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }

  /// The names in `dir`, sorted.
  static std::vector<std::string> names(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }

  /// Expects `f` to throw FileWriteError for `path` whose reason contains `fragment`.
  template <class F>
  static void expect_refused(F&& f, const fs::path& path, const std::string& fragment) {
    try {
      f();
      ADD_FAILURE() << "expected FileWriteError for " << path;
    } catch (const FileWriteError& e) {
      EXPECT_EQ(e.path(), path.string());
      EXPECT_NE(e.reason().find(fragment), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": ", 0), 0u) << e.what();
    }
  }

  fs::path dir_;
};

TEST_F(AtomicFileTest, WritesAndReplacesContentLeavingOnlyTheTarget) {
  const fs::path p = dir_ / "a.txt";
  write_file_atomic(p, std::string_view("first version\n"));
  EXPECT_EQ(slurp(p), "first version\n");
  const std::vector<std::uint8_t> bytes = {0, 1, 2, 255, '\n'};
  write_file_atomic(p, std::span<const std::uint8_t>(bytes));
  EXPECT_EQ(slurp(p), std::string("\0\1\2\xff\n", 5));
  write_file_atomic(p, std::string_view());
  EXPECT_EQ(fs::file_size(p), 0u);
  EXPECT_EQ(names(dir_), std::vector<std::string>{"a.txt"});
}

TEST_F(AtomicFileTest, StreamsInPiecesAndOnlyCommitMakesTheTarget) {
  const fs::path p = dir_ / "stream.bin";
  AtomicFile f(p);
  EXPECT_EQ(f.temporary_path().parent_path(), dir_);  // beside the target: rename stays atomic
  EXPECT_TRUE(is_atomic_temporary(f.temporary_path().filename().string()));
  f.write("abc");
  f.write(std::string(100000, 'x'));  // past the buffer: written through
  for (int i = 0; i < 1000; ++i) f.write("0123456789");
  EXPECT_FALSE(fs::exists(p));
  f.commit();
  std::string expected = "abc" + std::string(100000, 'x');
  for (int i = 0; i < 1000; ++i) expected += "0123456789";
  EXPECT_EQ(slurp(p), expected);
  EXPECT_EQ(names(dir_), std::vector<std::string>{"stream.bin"});
}

TEST_F(AtomicFileTest, TwoOpenWritersOfOneTargetUseDifferentTemporaryFiles) {
  const fs::path p = dir_ / "same.txt";
  AtomicFile a(p);
  AtomicFile b(p);
  EXPECT_NE(a.temporary_path(), b.temporary_path());
  a.write("a");
  b.write("b");
  a.commit();
  b.commit();
  EXPECT_EQ(slurp(p), "b");
  EXPECT_EQ(names(dir_), std::vector<std::string>{"same.txt"});
}

TEST_F(AtomicFileTest, AMissingDirectoryOrAFileAsParentThrowsNamingTheTarget) {
  expect_refused([&] { write_file_atomic(dir_ / "no" / "such" / "x.txt", "x"); },
                 dir_ / "no" / "such" / "x.txt", "No such file or directory");
  write_file_atomic(dir_ / "plain", "I am a file");
  expect_refused([&] { write_file_atomic(dir_ / "plain" / "x.txt", "x"); },
                 dir_ / "plain" / "x.txt", "Not a directory");
  EXPECT_EQ(slurp(dir_ / "plain"), "I am a file");
  EXPECT_EQ(names(dir_), std::vector<std::string>{"plain"});
}

TEST_F(AtomicFileTest, ARefusedRenameKeepsTheOldTargetAndRemovesTheTemporaryFile) {
  // A directory is never a target (the writing rule's backstop), whoever runs the test.
  const fs::path target = dir_ / "busy";
  fs::create_directories(target);
  write_file_atomic(target / "inside.txt", "kept");
  expect_refused([&] { write_file_atomic(target, "new"); }, target,
                 "will not replace something that is not a regular file");
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_EQ(slurp(target / "inside.txt"), "kept");
  EXPECT_EQ(names(dir_), std::vector<std::string>{"busy"});
  // A non-empty directory that appears while the file is written: the rename is refused.
  const fs::path late = dir_ / "late";
  expect_refused(
      [&] {
        AtomicFile f(late);
        f.write("new");
        fs::create_directories(late / "x");
        f.commit();
      },
      late, "cannot rename into place");
  EXPECT_TRUE(fs::is_directory(late / "x"));
  EXPECT_EQ(names(dir_), (std::vector<std::string>{"busy", "late"}));
}

TEST_F(AtomicFileTest, ARefusedWriteKeepsTheOldContentAndRemovesTheTemporaryFile) {
  const fs::path p = dir_ / "big.txt";
  write_file_atomic(p, "old content");
  // A file-size limit makes write() fail with EFBIG, as a full disk fails it, even for root.
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  expect_refused([&] { write_file_atomic(p, std::string(20000, 'n')); }, p, "write failed");
  expect_refused([&] { write_file_atomic(p, std::string(200000, 'n')); }, p, "write failed");
  {
    AtomicFile f(p);
    f.write("fits");
    expect_refused(
        [&] {
          f.write(std::string(20000, 'n'));  // buffered: the failure may come at commit()
          f.commit();
        },
        p, "write failed");
    EXPECT_THROW(f.commit(), std::logic_error);  // a failed file cannot be committed
  }
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &saved), 0);
  EXPECT_EQ(slurp(p), "old content");
  EXPECT_EQ(names(dir_), std::vector<std::string>{"big.txt"});
}

TEST_F(AtomicFileTest, AnAbandonedStreamKeepsTheOldContentAndRemovesTheTemporaryFile) {
  const fs::path p = dir_ / "t.csv";
  write_file_atomic(p, "old\n");
  try {
    AtomicFile f(p);
    f.write("half a ");
    throw std::runtime_error("the caller failed midway");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(slurp(p), "old\n");
  EXPECT_EQ(names(dir_), std::vector<std::string>{"t.csv"});
}

TEST(AtomicTemporaryName, RecognisesOnlyTheWritersTemporaryNames) {
  EXPECT_TRUE(is_atomic_temporary("metrics.csv.tmp.1234"));
  EXPECT_TRUE(is_atomic_temporary("metrics.csv.tmp.1234.0"));
  EXPECT_TRUE(is_atomic_temporary("a.png.tmp.7.42"));
  EXPECT_FALSE(is_atomic_temporary("metrics.csv"));
  EXPECT_FALSE(is_atomic_temporary(".tmp.12"));
  EXPECT_FALSE(is_atomic_temporary("x.tmp."));
  EXPECT_FALSE(is_atomic_temporary("x.tmp.12."));
  EXPECT_FALSE(is_atomic_temporary("x.tmp.12.3.4"));
  EXPECT_FALSE(is_atomic_temporary("x.tmp.abc"));
  EXPECT_FALSE(is_atomic_temporary("x.tmp.1a.2"));
}

}  // namespace
}  // namespace pitch::learning

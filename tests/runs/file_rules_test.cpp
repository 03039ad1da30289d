// The one writing rule and the one reader rule for files (tools/runs/output_files.h,
// learning/input_file.h): a device node made in the test's own folder (mknod, as root), a FIFO,
// a directory, symlinks to them and a user's file are never replaced nor opened, a file with its
// kind's signature is, and readers refuse non-regular and oversized files before reading.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "learning/input_file.h"
#include "tests/runs/run_test_files.h"
#include "tools/runs/errors.h"
#include "tools/runs/experiment.h"
#include "tools/runs/output_files.h"

namespace pitch::runs {
namespace {

namespace fs = std::filesystem;
using testing::fresh;
using testing::slurp;

constexpr std::string_view kSignature = "<?xml version=\"1.0\"?>\n<!-- pitch -->\n";

void put(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

/// The file type of `p` itself (symlinks not followed), as lstat's S_IFMT bits.
mode_t type_of(const fs::path& p) {
  struct stat st {};
  EXPECT_EQ(::lstat(p.c_str(), &st), 0) << p;
  return st.st_mode & S_IFMT;
}

/// Expects every writer to refuse `p` with an InputError naming it and `why`, leaving it as is.
void expect_refused(const fs::path& p, const std::string& why) {
  const mode_t before = type_of(p);
  EXPECT_NE(output_file_problem(p, kSignature).find(why), std::string::npos)
      << output_file_problem(p, kSignature);
  try {
    write_output_file(p, std::string(kSignature) + "<x/>\n", kSignature);
    ADD_FAILURE() << p << " was written";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
  }
  if (why.find("not a file pitch wrote") == std::string::npos) {
    EXPECT_THROW(write_file_atomic(p, std::string("x")), InputError) << p;
  }
  EXPECT_EQ(type_of(p), before) << p << " changed type";
}

TEST(FileRules, DeviceNodeInTheTestsFolderIsNeverReplacedNorRead) {
  if (::geteuid() != 0) GTEST_SKIP() << "mknod of a character device needs root; not root here";
  const fs::path dir = fresh("rules_device");
  fs::create_directories(dir);
  const fs::path dev = dir / "null";
  // The same device as /dev/null, made here so that a failure replaces nothing of the system's.
  ASSERT_EQ(::mknod(dev.c_str(), S_IFCHR | 0666, ::makedev(1, 3)), 0) << std::strerror(errno);
  expect_refused(dev, "a character device");
  const fs::path link = dir / "link";
  fs::create_symlink(dev, link);
  expect_refused(link, "a symlink to something that is not a regular file");
  EXPECT_EQ(type_of(dev), S_IFCHR);
  try {
    (void)read_file(dev);
    ADD_FAILURE() << "read a device";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("character device"), std::string::npos) << e.what();
  }
}

TEST(FileRules, FifoDirectoryAndSymlinksAreRefused) {
  const fs::path dir = fresh("rules_special");
  fs::create_directories(dir / "sub");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0644), 0);
  expect_refused(dir / "fifo", "a FIFO");
  expect_refused(dir / "sub", "a directory");
  put(dir / "theirs", std::string(kSignature) + "<x/>\n");
  fs::create_symlink(dir / "theirs", dir / "link");
  expect_refused(dir / "link", "a symlink");
  EXPECT_EQ(slurp(dir / "theirs"), std::string(kSignature) + "<x/>\n");
  // The reader rule: a FIFO is refused without blocking in open(), a directory by name.
  EXPECT_THROW((void)read_file(dir / "fifo"), InputError);
  EXPECT_THROW((void)read_file(dir / "sub"), InputError);
  EXPECT_THROW((void)learning::read_input_file(dir / "fifo", 100), learning::InputFileError);
}

TEST(FileRules, AUsersFileIsKeptAFileOfTheKindIsReplaced) {
  const fs::path dir = fresh("rules_regular");
  fs::create_directories(dir);
  put(dir / "notes.xml", "<?xml version=\"1.0\"?>\n<notes>mine</notes>\n");
  expect_refused(dir / "notes.xml", "not a file pitch wrote");
  EXPECT_EQ(slurp(dir / "notes.xml"), "<?xml version=\"1.0\"?>\n<notes>mine</notes>\n");
  put(dir / "report.xml", std::string(kSignature) + "<old/>\n");
  write_output_file(dir / "report.xml", std::string(kSignature) + "<new/>\n", kSignature);
  EXPECT_EQ(slurp(dir / "report.xml"), std::string(kSignature) + "<new/>\n");
  write_output_file(dir / "absent.xml", std::string(kSignature), kSignature);
  EXPECT_TRUE(fs::is_regular_file(dir / "absent.xml"));
  // A parent that is a file.
  EXPECT_THROW(check_output_file(dir / "notes.xml" / "x"), InputError);
}

TEST(FileRules, ReadersBoundTheSizeBeforeReading) {
  const fs::path dir = fresh("rules_size");
  fs::create_directories(dir);
  put(dir / "big", std::string(1000, 'x'));
  EXPECT_EQ(read_file(dir / "big", 1000).size(), 1000u);
  try {
    (void)read_file(dir / "big", 999);
    ADD_FAILURE() << "read past the bound";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("1000 bytes, more than the 999"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)read_file(dir / "absent"), InputError);
  // /dev/zero behind a symlink: refused by type, never read.
  fs::create_symlink("/dev/zero", dir / "zero");
  EXPECT_THROW((void)read_file(dir / "zero"), InputError);
}

TEST(CheckpointState, CountsAreWholeNumbersFromZeroTo2p53) {
  EXPECT_EQ(state_count({{"physics_steps", 12}}, "physics_steps"), 12u);
  for (const nlohmann::json& bad :
       {nlohmann::json(-5), nlohmann::json(1.5), nlohmann::json("7"), nlohmann::json(1e300),
        nlohmann::json(std::uint64_t{1} << 60)}) {
    try {
      (void)state_count({{"physics_steps", bad}}, "physics_steps");
      ADD_FAILURE() << "accepted " << bad.dump();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("/experiment/physics_steps"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_THROW((void)state_count(nlohmann::json::object(), "goals"), InputError);
}

}  // namespace
}  // namespace pitch::runs

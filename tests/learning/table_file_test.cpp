// Table files: round trips, and each kind of bad file refused with a message that says which.
#include "learning/table_file.h"
#include "learning/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace pitch::learning {
namespace {

namespace fs = std::filesystem;

class TableFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pitch_table_file_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path path(const std::string& name) const { return dir_ / name; }

  static TableInfo info() {
    TableInfo i;
    i.algorithm = Algorithm::OptimizedSarsa;
    i.alpha = 0.5;
    i.gamma = 0.9;
    i.epsilon = 0.1;
    i.beta = 0.25;
    i.world_hash = 0x0123456789abcdefULL;
    return i;
  }

  static QTable sample(std::uint32_t states = 10, std::uint32_t actions = 4) {
    QTable q(states, actions, -0.5f);
    for (std::size_t i = 0; i < q.size(); ++i) q.data()[i] = static_cast<float>(i) * 0.25f - 3.0f;
    return q;
  }

  static std::vector<char> read_all(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  static void write_all(const fs::path& p, const std::vector<char>& bytes) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }

  /// Expects `load` to throw TableFileError naming `file` whose reason contains `fragment`.
  static void expect_refused(const std::function<void()>& load, const fs::path& file,
                             const std::string& fragment) {
    try {
      load();
      ADD_FAILURE() << "loaded a bad file; expected: " << fragment;
    } catch (const TableFileError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(file.string()), std::string::npos) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  }

  fs::path dir_;
};

TEST_F(TableFileTest, DenseRoundTripKeepsValuesAndInfo) {
  const QTable q = sample();
  save_table(path("q.qtable"), q, info());
  EXPECT_EQ(fs::file_size(path("q.qtable")), kTableHeaderBytes + q.size() * 4 + 8);
  TableInfo got;
  const QTable back = load_q_table(path("q.qtable"), 10, 4, &got);
  EXPECT_EQ(std::memcmp(back.data(), q.data(), q.size() * 4), 0);
  EXPECT_FLOAT_EQ(back.initial_value(), -0.5f);
  EXPECT_EQ(got.algorithm, Algorithm::OptimizedSarsa);
  EXPECT_DOUBLE_EQ(got.alpha, 0.5);
  EXPECT_DOUBLE_EQ(got.gamma, 0.9);
  EXPECT_DOUBLE_EQ(got.epsilon, 0.1);
  EXPECT_DOUBLE_EQ(got.beta, 0.25);
  EXPECT_EQ(got.world_hash, 0x0123456789abcdefULL);
  const TableHeader h = read_table_header(path("q.qtable"));
  EXPECT_EQ(h.kind, TableFileKind::DenseQ);
  EXPECT_EQ(h.version, kTableFormatVersion);
  EXPECT_EQ(h.states, 10u);
  EXPECT_EQ(h.actions, 4u);
}

TEST_F(TableFileTest, SparseAndVRoundTrip) {
  SparseQTable s(1000, 3, 1.5f);
  s.at(999, 2) = 4.0f;
  s.at(7, 0) = -2.0f;
  save_table(path("s.qtable"), s, info());
  const SparseQTable sb = load_sparse_q_table(path("s.qtable"), 1000, 3);
  EXPECT_EQ(sb.stored_rows(), 2u);
  EXPECT_FLOAT_EQ(sb.value(999, 2), 4.0f);
  EXPECT_FLOAT_EQ(sb.value(7, 0), -2.0f);
  EXPECT_FLOAT_EQ(sb.value(500, 1), 1.5f);
  const AnyQTable any = load_any_q_table(path("s.qtable"), 1000, 3);
  EXPECT_TRUE(std::holds_alternative<SparseQTable>(any));

  VTable v(5);
  v(3) = 9.0f;
  save_table(path("v.vtable"), v, info());
  EXPECT_FLOAT_EQ(load_v_table(path("v.vtable"), 5)(3), 9.0f);
}

TEST_F(TableFileTest, WritesAtomicallyAndReplaces) {
  save_table(path("q.qtable"), sample(), info());
  QTable other(10, 4, 7.0f);
  save_table(path("q.qtable"), other, info());
  EXPECT_FLOAT_EQ(load_q_table(path("q.qtable"), 10, 4).value(9, 3), 7.0f);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) {
    ++files;
    EXPECT_EQ(e.path().filename(), "q.qtable");  // no temp file left behind
  }
  EXPECT_EQ(files, 1);
  // A write the machine refuses is a FileWriteError (the CLI's exit 1), not a bad input.
  try {
    save_table(path("missing/dir/q.qtable"), other, info());
    ADD_FAILURE() << "wrote into a missing directory";
  } catch (const FileWriteError& e) {
    EXPECT_EQ(e.path(), path("missing/dir/q.qtable").string());
    EXPECT_NE(std::string(e.what()).find("cannot create"), std::string::npos) << e.what();
  }
}

TEST_F(TableFileTest, RefusesAMissingFile) {
  expect_refused([&] { load_q_table(path("nope.qtable"), 10, 4); }, path("nope.qtable"),
                 "cannot open");
}

TEST_F(TableFileTest, RefusesATruncatedFile) {
  save_table(path("q.qtable"), sample(), info());
  std::vector<char> bytes = read_all(path("q.qtable"));
  for (std::size_t keep :
       {bytes.size() - 1, bytes.size() - 9, std::size_t{100}, std::size_t{20}, std::size_t{0}}) {
    write_all(path("t.qtable"), std::vector<char>(bytes.begin(), bytes.begin() + keep));
    expect_refused([&] { load_q_table(path("t.qtable"), 10, 4); }, path("t.qtable"), "truncated");
  }
}

TEST_F(TableFileTest, RefusesAFlippedByte) {
  save_table(path("q.qtable"), sample(), info());
  const std::vector<char> bytes = read_all(path("q.qtable"));
  // Anywhere in the hyperparameters, the payload or the checksum.
  for (std::size_t at :
       {std::size_t{50}, std::size_t{90}, kTableHeaderBytes + 5, bytes.size() - 2}) {
    std::vector<char> bad = bytes;
    bad[at] ^= 0x10;
    write_all(path("c.qtable"), bad);
    expect_refused([&] { load_q_table(path("c.qtable"), 10, 4); }, path("c.qtable"),
                   "checksum mismatch");
  }
  // In the dimensions: inconsistent with the row count, or with the file length.
  std::vector<char> bad = bytes;
  bad[16] ^= 0x01;  // states 10 -> 11, rows still 10
  write_all(path("d.qtable"), bad);
  expect_refused([&] { load_q_table(path("d.qtable"), 10, 4); }, path("d.qtable"),
                 "corrupt header: impossible dimensions");
  bad = bytes;
  bad[24] ^= 0x01;  // actions 4 -> 5: the payload would be longer than the file
  write_all(path("a.qtable"), bad);
  expect_refused([&] { load_q_table(path("a.qtable"), 10, 4); }, path("a.qtable"), "truncated");
}

TEST_F(TableFileTest, EveryAlgorithmRoundTripsAndAnUnknownOneIsRefused) {
  // sarsa-lambda (4) included: the unit-tile weights of a gridworld or ball-finding run.
  for (Algorithm a : {Algorithm::Sarsa, Algorithm::QLearning, Algorithm::OptimizedSarsa,
                      Algorithm::Td0, Algorithm::SarsaLambda}) {
    TableInfo i = info();
    i.algorithm = a;
    save_table(path("q.qtable"), sample(), i);
    EXPECT_EQ(read_table_header(path("q.qtable")).info.algorithm, a) << to_string(a);
  }
  std::vector<char> bytes = read_all(path("q.qtable"));
  bytes[40] = 5;  // the u32 algorithm field, past the last algorithm
  write_all(path("u.qtable"), bytes);
  expect_refused([&] { read_table_header(path("u.qtable")); }, path("u.qtable"),
                 "corrupt header: unknown algorithm 5");
}

TEST_F(TableFileTest, RefusesWrongMagic) {
  save_table(path("q.qtable"), sample(), info());
  std::vector<char> bytes = read_all(path("q.qtable"));
  bytes[0] = 'X';
  write_all(path("m.qtable"), bytes);
  expect_refused([&] { load_q_table(path("m.qtable"), 10, 4); }, path("m.qtable"), "wrong magic");
  write_all(path("text.qtable"), std::vector<char>(200, 'a'));
  expect_refused([&] { read_table_header(path("text.qtable")); }, path("text.qtable"),
                 "wrong magic");
}

TEST_F(TableFileTest, RefusesAnotherFormatVersion) {
  save_table(path("q.qtable"), sample(), info());
  std::vector<char> bytes = read_all(path("q.qtable"));
  bytes[8] = static_cast<char>(kTableFormatVersion + 1);
  write_all(path("v2.qtable"), bytes);
  expect_refused([&] { load_q_table(path("v2.qtable"), 10, 4); }, path("v2.qtable"),
                 "format version 2, this build reads version 1");
}

TEST_F(TableFileTest, RefusesOtherDimensionsOrKind) {
  save_table(path("q.qtable"), sample(), info());
  expect_refused([&] { load_q_table(path("q.qtable"), 11, 4); }, path("q.qtable"),
                 "dimensions mismatch: the file holds 10 states x 4 actions, expected 11 x 4");
  expect_refused([&] { load_q_table(path("q.qtable"), 10, 5); }, path("q.qtable"),
                 "dimensions mismatch");
  expect_refused([&] { load_sparse_q_table(path("q.qtable"), 10, 4); }, path("q.qtable"),
                 "holds a dense Q table, expected a sparse Q table");
  expect_refused([&] { load_v_table(path("q.qtable"), 10); }, path("q.qtable"),
                 "holds a dense Q table, expected a dense V table");
}

TEST_F(TableFileTest, HugeHeaderClaimsAreCheckedAgainstTheFileLength) {
  save_table(path("q.qtable"), sample(), info());
  std::vector<char> bytes = read_all(path("q.qtable"));
  const std::uint64_t huge = 0xFFFFFFFFull;
  std::memcpy(bytes.data() + 16, &huge, 8);  // states
  std::memcpy(bytes.data() + 24, &huge, 8);  // actions
  std::memcpy(bytes.data() + 32, &huge, 8);  // rows
  write_all(path("h.qtable"), bytes);
  // Must fail on the length check, before any allocation of ~2^66 bytes.
  expect_refused([&] { load_q_table(path("h.qtable"), 0xFFFFFFFFu, 0xFFFFFFFFu); },
                 path("h.qtable"), "truncated");
}

TEST(Fnv1a64, MatchesTheReferenceValues) {
  EXPECT_EQ(fnv1a64("", 0), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a", 1), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar", 6), 0x85944171f73967e8ULL);
}

}  // namespace
}  // namespace pitch::learning

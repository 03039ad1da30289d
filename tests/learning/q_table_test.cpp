// Dense, sparse and state-value tables: shape, alignment, memory accounting, limits.
#include "learning/q_table.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "learning/sparse_q_table.h"
#include "learning/table_concepts.h"
#include "learning/v_table.h"

namespace pitch::learning {
namespace {

static_assert(ActionValueTable<QTable>);
static_assert(ActionValueTable<SparseQTable>);

constexpr std::uint32_t kBallFindingStates = 1602u * 1602u;  // 2,566,404

TEST(QTable, IsRowMajorAndAligned) {
  QTable q(3, 5, 0.25f);
  EXPECT_EQ(q.num_states(), 3u);
  EXPECT_EQ(q.num_actions(), 5u);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(q.data()) % 64, 0u);
  EXPECT_FLOAT_EQ(q(2, 4), 0.25f);
  q(1, 2) = 7.0f;
  EXPECT_FLOAT_EQ(q.data()[1 * 5 + 2], 7.0f);
  EXPECT_EQ(q.row(1) + 2, &q.data()[7]);
  q(1, 4) = 9.0f;
  EXPECT_FLOAT_EQ(q.max_value(1), 9.0f);
}

TEST(QTable, StatesItsMemory) {
  EXPECT_EQ(QTable::bytes_for(kBallFindingStates, 5), 51'328'080u);
  EXPECT_EQ(QTable(10, 4).memory_bytes(), 160u);
  EXPECT_EQ(QTable::bytes_for(UINT64_MAX / 2, 5), UINT64_MAX);  // saturates
}

TEST(QTable, HoldsTheBallFindingTable) {
  QTable q(kBallFindingStates, 5);
  EXPECT_EQ(q.size(), static_cast<std::size_t>(kBallFindingStates) * 5);
  q(kBallFindingStates - 1, 4) = 1.0f;
  EXPECT_FLOAT_EQ(q.value(kBallFindingStates - 1, 4), 1.0f);
}

TEST(QTable, RefusesATableOverTheLimitBeforeAllocating) {
  try {
    QTable q(UINT32_MAX, 1000);  // ~17 TB: must not be attempted
    FAIL() << "no exception";
  } catch (const TableTooLarge& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("4294967295 states x 1000 actions"), std::string::npos) << what;
    EXPECT_NE(what.find("17179869180000"), std::string::npos) << what;
    EXPECT_EQ(e.limit(), kDefaultMaxTableBytes);
  }
  EXPECT_THROW(QTable(1000, 5, 0.0f, 19'999), TableTooLarge);
  EXPECT_NO_THROW(QTable(1000, 5, 0.0f, 20'000));
}

TEST(QTable, RefusesZeroDimensions) {
  EXPECT_THROW(QTable(0, 5), std::invalid_argument);
  EXPECT_THROW(QTable(5, 0), std::invalid_argument);
}

TEST(QTable, CopiesAreDeep) {
  QTable a(2, 2);
  a(0, 0) = 1.0f;
  QTable b = a;
  b(0, 0) = 2.0f;
  EXPECT_FLOAT_EQ(a(0, 0), 1.0f);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(b.data()) % 64, 0u);
}

TEST(SparseQTable, ReadsInitialUntilWritten) {
  SparseQTable q(kBallFindingStates, 5, -1.0f);
  EXPECT_FLOAT_EQ(q.value(123456, 3), -1.0f);
  EXPECT_EQ(q.stored_rows(), 0u);
  EXPECT_EQ(q.memory_bytes(), 0u);
  q.at(123456, 3) = 4.0f;
  EXPECT_EQ(q.stored_rows(), 1u);
  EXPECT_FLOAT_EQ(q.value(123456, 3), 4.0f);
  EXPECT_FLOAT_EQ(q.value(123456, 2), -1.0f);
  EXPECT_FLOAT_EQ(q.max_value(123456), 4.0f);
  EXPECT_FLOAT_EQ(q.max_value(7), -1.0f);
  EXPECT_EQ(q.memory_bytes(), SparseQTable::bytes_for(1, 5));
  EXPECT_GT(SparseQTable::bytes_for(1, 5), 20u);
}

TEST(SparseQTable, RefusesToGrowOverTheLimit) {
  SparseQTable q(1000, 5, 0.0f, SparseQTable::bytes_for(3, 5));
  q.at(1, 0) = 1.0f;
  q.at(2, 0) = 1.0f;
  q.at(3, 0) = 1.0f;
  q.at(3, 1) = 1.0f;  // existing row: fine
  EXPECT_THROW(q.at(4, 0) = 1.0f, TableTooLarge);
  EXPECT_EQ(q.stored_rows(), 3u);
}

TEST(VTable, HoldsOneValuePerState) {
  VTable v(kBallFindingStates, 0.5f);
  EXPECT_EQ(v.memory_bytes(), 4u * kBallFindingStates);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % 64, 0u);
  EXPECT_FLOAT_EQ(v(17), 0.5f);
  EXPECT_THROW(VTable(100, 0.0f, 399), TableTooLarge);
  EXPECT_THROW(VTable(0), std::invalid_argument);
}

}  // namespace
}  // namespace pitch::learning

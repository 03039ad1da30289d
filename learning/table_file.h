// pitch::learning: the versioned binary table file (*.qtable), written atomically.
//
// Layout, little-endian: a 96-byte header
//   magic "PITCHTAB" | u32 version | u32 kind | u64 states | u64 actions | u64 rows |
//   u32 algorithm | u32 actors | f64 alpha | f64 gamma | f64 epsilon | f64 beta |
//   f64 initial value | u64 world hash
// then the payload (dense Q: states*actions f32 row-major; V: states f32; sparse Q: `rows`
// records of u32 state + actions f32) and a u64 FNV-1a 64 checksum of header + payload.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "learning/algorithm.h"
#include "learning/q_table.h"
#include "learning/rollout.h"
#include "learning/sparse_q_table.h"
#include "learning/table_errors.h"
#include "learning/v_table.h"

namespace pitch::learning {

/// The format version this build writes and reads.
inline constexpr std::uint32_t kTableFormatVersion = 1;
/// Bytes of the header.
inline constexpr std::size_t kTableHeaderBytes = 96;

/// What a file holds.
enum class TableFileKind : std::uint32_t { DenseQ = 0, SparseQ = 1, DenseV = 2 };

/// "dense Q", "sparse Q", "dense V".
const char* to_string(TableFileKind kind);

/// How a table was learned, stored alongside it.
struct TableInfo {
  Algorithm algorithm = Algorithm::Sarsa;
  double alpha = 0.0;  ///< initial alpha (1 for 1/n)
  double gamma = 0.0;
  double epsilon = 0.0;  ///< initial epsilon
  double beta = 0.0;
  std::uint64_t world_hash = 0;  ///< the world's content hash, given by the caller
  /// Actors that acted on and updated this table: 1, or K when optimized SARSA with beta = 1
  /// shares one table (learning::shares_one_table). Older files (a reserved 0 there) read as 1.
  std::uint32_t actors = 1;
};

/// A file's header, as read by read_table_header.
struct TableHeader {
  std::uint32_t version = 0;
  TableFileKind kind = TableFileKind::DenseQ;
  std::uint64_t states = 0;
  std::uint64_t actions = 0;  ///< 1 for a V table
  std::uint64_t rows = 0;     ///< stored rows (== states when dense)
  float initial_value = 0.0f;
  TableInfo info;
};

/// FNV-1a 64 of `n` bytes, continuing from `hash` (the checksum of table files; also usable for
/// content hashes).
std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t hash = 0xcbf29ce484222325ULL);

/// Writes `q` to `path` by the one atomic writer's rule (learning/atomic_file.h: temporary file
/// beside it, fsync, rename, directory fsync); FileWriteError on any I/O failure (the machine's
/// refusal, e.g. a full disk: the temporary file is removed, an old file at `path` is kept).
void save_table(const std::filesystem::path& path, const QTable& q, const TableInfo& info);
/// Writes a sparse table (its stored rows) atomically.
void save_table(const std::filesystem::path& path, const SparseQTable& q, const TableInfo& info);
/// Writes a V table atomically.
void save_table(const std::filesystem::path& path, const VTable& v, const TableInfo& info);
/// Writes whichever Q table `q` holds.
void save_table(const std::filesystem::path& path, const AnyQTable& q, const TableInfo& info);

/// Reads and checks a file's header and length (magic, version, kind, size; not the checksum).
/// TableFileError says which check failed.
TableHeader read_table_header(const std::filesystem::path& path);

/// Loads a dense Q table of exactly `states` x `actions`, verifying everything (TableFileError
/// "truncated", "wrong magic", "format version", "holds a ... table", "dimensions",
/// "checksum mismatch"); fills `info` if given. A table over max_bytes throws TableTooLarge.
QTable load_q_table(const std::filesystem::path& path, std::uint32_t states, std::uint32_t actions,
                    TableInfo* info = nullptr, std::uint64_t max_bytes = kDefaultMaxTableBytes);
/// Loads a sparse Q table of `states` x `actions`, with the same checks.
SparseQTable load_sparse_q_table(const std::filesystem::path& path, std::uint32_t states,
                                 std::uint32_t actions, TableInfo* info = nullptr,
                                 std::uint64_t max_bytes = kDefaultMaxTableBytes);
/// Loads a V table of `states`, with the same checks.
VTable load_v_table(const std::filesystem::path& path, std::uint32_t states,
                    TableInfo* info = nullptr, std::uint64_t max_bytes = kDefaultMaxTableBytes);
/// Loads a dense or sparse Q table, whichever the file holds.
AnyQTable load_any_q_table(const std::filesystem::path& path, std::uint32_t states,
                           std::uint32_t actions, TableInfo* info = nullptr,
                           std::uint64_t max_bytes = kDefaultMaxTableBytes);

}  // namespace pitch::learning

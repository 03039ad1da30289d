#include "learning/table_file.h"

#include <algorithm>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "learning/atomic_file.h"
#include "learning/input_file.h"

namespace pitch::learning {

static_assert(std::endian::native == std::endian::little,
              "table files store little-endian floats; add byte swapping for this platform");

namespace {

constexpr char kMagic[8] = {'P', 'I', 'T', 'C', 'H', 'T', 'A', 'B'};
constexpr std::size_t kChecksumBytes = 8;
constexpr std::size_t kChunk = 1 << 20;

std::string errno_text() {
  return std::strerror(errno);
}

// Header field offsets.
enum : std::size_t {
  kOffVersion = 8,
  kOffKind = 12,
  kOffStates = 16,
  kOffActions = 24,
  kOffRows = 32,
  kOffAlgorithm = 40,
  kOffActors = 44,
  kOffAlpha = 48,
  kOffGamma = 56,
  kOffEpsilon = 64,
  kOffBeta = 72,
  kOffInitial = 80,
  kOffWorldHash = 88,
};

template <class T>
void put(unsigned char* h, std::size_t off, T v) {
  std::memcpy(h + off, &v, sizeof(T));
}
template <class T>
T get(const unsigned char* h, std::size_t off) {
  T v;
  std::memcpy(&v, h + off, sizeof(T));
  return v;
}

/// Bytes of one payload record (a row), per kind.
std::uint64_t row_bytes(TableFileKind kind, std::uint64_t actions) {
  switch (kind) {
    case TableFileKind::DenseQ:
      return saturating_mul(actions, 4);
    case TableFileKind::SparseQ:
      return saturating_add(4, saturating_mul(actions, 4));
    case TableFileKind::DenseV:
      return 4;
  }
  return 0;
}

std::uint64_t file_bytes(TableFileKind kind, std::uint64_t actions, std::uint64_t rows) {
  return saturating_add(kTableHeaderBytes + kChecksumBytes,
                        saturating_mul(rows, row_bytes(kind, actions)));
}

// --- writing -------------------------------------------------------------------------------

/// The one atomic writer (learning/atomic_file.h) plus the running checksum. Its errors stay
/// FileWriteError: the machine refused (a full disk, no permission), not the input.
class ChecksummedWriter {
 public:
  explicit ChecksummedWriter(const std::filesystem::path& path) : file_(path) {}
  void write(const void* data, std::size_t n) {
    hash_ = fnv1a64(data, n, hash_);
    file_.write(data, n);
  }
  void commit() {
    const std::uint64_t sum = hash_;
    file_.write(&sum, sizeof(sum));
    file_.commit();
  }

 private:
  AtomicFile file_;
  std::uint64_t hash_ = fnv1a64(nullptr, 0);
};

void make_header(unsigned char* h, TableFileKind kind, std::uint64_t states, std::uint64_t actions,
                 std::uint64_t rows, float initial, const TableInfo& info) {
  std::memset(h, 0, kTableHeaderBytes);
  std::memcpy(h, kMagic, sizeof(kMagic));
  put<std::uint32_t>(h, kOffVersion, kTableFormatVersion);
  put<std::uint32_t>(h, kOffKind, static_cast<std::uint32_t>(kind));
  put<std::uint64_t>(h, kOffStates, states);
  put<std::uint64_t>(h, kOffActions, actions);
  put<std::uint64_t>(h, kOffRows, rows);
  put<std::uint32_t>(h, kOffAlgorithm, static_cast<std::uint32_t>(info.algorithm));
  put<std::uint32_t>(h, kOffActors, info.actors);
  put<double>(h, kOffAlpha, info.alpha);
  put<double>(h, kOffGamma, info.gamma);
  put<double>(h, kOffEpsilon, info.epsilon);
  put<double>(h, kOffBeta, info.beta);
  put<double>(h, kOffInitial, static_cast<double>(initial));
  put<std::uint64_t>(h, kOffWorldHash, info.world_hash);
}

void write_dense(const std::filesystem::path& path, TableFileKind kind, std::uint64_t states,
                 std::uint64_t actions, float initial, const float* data, std::size_t n,
                 const TableInfo& info) {
  unsigned char h[kTableHeaderBytes];
  make_header(h, kind, states, actions, states, initial, info);
  ChecksummedWriter w(path);
  w.write(h, sizeof(h));
  const char* p = reinterpret_cast<const char*>(data);
  std::size_t bytes = n * sizeof(float);
  while (bytes > 0) {
    const std::size_t c = bytes < kChunk ? bytes : kChunk;
    w.write(p, c);
    p += c;
    bytes -= c;
  }
  w.commit();
}

// --- reading -------------------------------------------------------------------------------

class Reader {
 public:
  explicit Reader(const std::filesystem::path& path) : path_(path.string()) {
    // The reader rule (input_file.h): refused before the open unless a regular file, opened
    // without blocking so that a FIFO swapped in cannot hang it; the size is bounded below.
    if (const std::string why = input_file_problem(path, UINT64_MAX); !why.empty()) fail(why);
    fd_ = ::open(path_.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) fail("cannot open: " + errno_text());
    struct stat st {};
    if (::fstat(fd_, &st) != 0) fail("cannot stat: " + errno_text());
    if (!S_ISREG(st.st_mode)) fail("not a regular file");
    size_ = static_cast<std::uint64_t>(st.st_size);
  }
  ~Reader() {
    if (fd_ >= 0) ::close(fd_);
  }
  std::uint64_t size() const { return size_; }
  void read(void* data, std::size_t n, bool hash = true) {
    char* p = static_cast<char*>(data);
    std::size_t left = n;
    while (left > 0) {
      const ssize_t r = ::read(fd_, p, left);
      if (r < 0) {
        if (errno == EINTR) continue;
        fail("read failed: " + errno_text());
      }
      if (r == 0) fail("truncated: file ended early");
      p += r;
      left -= static_cast<std::size_t>(r);
    }
    if (hash) hash_ = fnv1a64(data, n, hash_);
  }
  void read_chunked(void* data, std::size_t n) {
    char* p = static_cast<char*>(data);
    while (n > 0) {
      const std::size_t c = n < kChunk ? n : kChunk;
      read(p, c);
      p += c;
      n -= c;
    }
  }
  void verify_checksum() {
    std::uint64_t stored = 0;
    read(&stored, sizeof(stored), /*hash=*/false);
    if (stored != hash_)
      fail("checksum mismatch (corrupt file): stored " + hex(stored) + ", computed " + hex(hash_));
  }
  [[noreturn]] void fail(const std::string& reason) const { throw TableFileError(path_, reason); }
  const std::string& path() const { return path_; }

 private:
  static std::string hex(std::uint64_t v) {
    char buf[19];
    std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(v));
    return buf;
  }
  std::string path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
  std::uint64_t hash_ = fnv1a64(nullptr, 0);
};

TableHeader parse_header(Reader& r) {
  const std::uint64_t min_size = kTableHeaderBytes + kChecksumBytes;
  if (r.size() < min_size)
    r.fail("truncated: " + std::to_string(r.size()) + " bytes, shorter than the " +
           std::to_string(min_size) + "-byte header and checksum");
  unsigned char h[kTableHeaderBytes];
  r.read(h, sizeof(h));
  if (std::memcmp(h, kMagic, sizeof(kMagic)) != 0) r.fail("wrong magic: not a pitch table file");
  TableHeader th;
  th.version = get<std::uint32_t>(h, kOffVersion);
  if (th.version != kTableFormatVersion)
    r.fail("format version " + std::to_string(th.version) + ", this build reads version " +
           std::to_string(kTableFormatVersion));
  const std::uint32_t kind = get<std::uint32_t>(h, kOffKind);
  if (kind > static_cast<std::uint32_t>(TableFileKind::DenseV))
    r.fail("corrupt header: unknown table kind " + std::to_string(kind));
  th.kind = static_cast<TableFileKind>(kind);
  th.states = get<std::uint64_t>(h, kOffStates);
  th.actions = get<std::uint64_t>(h, kOffActions);
  th.rows = get<std::uint64_t>(h, kOffRows);
  const std::uint32_t algo = get<std::uint32_t>(h, kOffAlgorithm);
  if (algo > static_cast<std::uint32_t>(Algorithm::SarsaLambda))
    r.fail("corrupt header: unknown algorithm " + std::to_string(algo));
  th.info.algorithm = static_cast<Algorithm>(algo);
  // Files from before this field held 0 here (reserved): one actor.
  th.info.actors = std::max<std::uint32_t>(1, get<std::uint32_t>(h, kOffActors));
  th.info.alpha = get<double>(h, kOffAlpha);
  th.info.gamma = get<double>(h, kOffGamma);
  th.info.epsilon = get<double>(h, kOffEpsilon);
  th.info.beta = get<double>(h, kOffBeta);
  th.initial_value = static_cast<float>(get<double>(h, kOffInitial));
  th.info.world_hash = get<std::uint64_t>(h, kOffWorldHash);
  if (th.states == 0 || th.states > UINT32_MAX || th.actions == 0 || th.actions > UINT32_MAX ||
      (th.kind == TableFileKind::DenseV && th.actions != 1) ||
      (th.kind != TableFileKind::SparseQ && th.rows != th.states) || th.rows > th.states)
    r.fail("corrupt header: impossible dimensions " + std::to_string(th.states) + " states x " +
           std::to_string(th.actions) + " actions, " + std::to_string(th.rows) + " rows");
  const std::uint64_t expected = file_bytes(th.kind, th.actions, th.rows);
  if (r.size() < expected)
    r.fail("truncated: the header promises " + std::to_string(expected) + " bytes, the file has " +
           std::to_string(r.size()));
  if (r.size() > expected)
    r.fail("corrupt: the header promises " + std::to_string(expected) + " bytes, the file has " +
           std::to_string(r.size()) + " (trailing data)");
  return th;
}

void expect(const Reader& r, const TableHeader& h, TableFileKind kind, std::uint64_t states,
            std::uint64_t actions) {
  if (h.kind != kind)
    r.fail(std::string("holds a ") + to_string(h.kind) + " table, expected a " + to_string(kind) +
           " table");
  if (h.states != states || h.actions != actions)
    r.fail("dimensions mismatch: the file holds " + std::to_string(h.states) + " states x " +
           std::to_string(h.actions) + " actions, expected " + std::to_string(states) + " x " +
           std::to_string(actions));
}

}  // namespace

const char* to_string(TableFileKind kind) {
  switch (kind) {
    case TableFileKind::DenseQ:
      return "dense Q";
    case TableFileKind::SparseQ:
      return "sparse Q";
    case TableFileKind::DenseV:
      return "dense V";
  }
  return "unknown";
}

std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t hash) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    hash ^= p[i];
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

void save_table(const std::filesystem::path& path, const QTable& q, const TableInfo& info) {
  write_dense(path, TableFileKind::DenseQ, q.num_states(), q.num_actions(), q.initial_value(),
              q.data(), q.size(), info);
}

void save_table(const std::filesystem::path& path, const VTable& v, const TableInfo& info) {
  write_dense(path, TableFileKind::DenseV, v.num_states(), 1, v.initial_value(), v.data(), v.size(),
              info);
}

void save_table(const std::filesystem::path& path, const SparseQTable& q, const TableInfo& info) {
  unsigned char h[kTableHeaderBytes];
  make_header(h, TableFileKind::SparseQ, q.num_states(), q.num_actions(), q.stored_rows(),
              q.initial_value(), info);
  ChecksummedWriter w(path);
  w.write(h, sizeof(h));
  const std::size_t record = 4 + 4 * static_cast<std::size_t>(q.num_actions());
  std::vector<char> buf;
  buf.reserve(kChunk + record);
  for (std::size_t i = 0; i < q.stored_rows(); ++i) {
    const std::uint32_t s = q.stored_state(i);
    const std::size_t at = buf.size();
    buf.resize(at + record);
    std::memcpy(buf.data() + at, &s, 4);
    std::memcpy(buf.data() + at + 4, q.row(s), record - 4);
    if (buf.size() >= kChunk) {
      w.write(buf.data(), buf.size());
      buf.clear();
    }
  }
  if (!buf.empty()) w.write(buf.data(), buf.size());
  w.commit();
}

void save_table(const std::filesystem::path& path, const AnyQTable& q, const TableInfo& info) {
  std::visit([&](const auto& t) { save_table(path, t, info); }, q);
}

TableHeader read_table_header(const std::filesystem::path& path) {
  Reader r(path);
  return parse_header(r);
}

QTable load_q_table(const std::filesystem::path& path, std::uint32_t states, std::uint32_t actions,
                    TableInfo* info, std::uint64_t max_bytes) {
  Reader r(path);
  const TableHeader h = parse_header(r);
  expect(r, h, TableFileKind::DenseQ, states, actions);
  QTable q(states, actions, h.initial_value, max_bytes);
  r.read_chunked(q.data(), q.size() * sizeof(float));
  r.verify_checksum();
  if (info) *info = h.info;
  return q;
}

VTable load_v_table(const std::filesystem::path& path, std::uint32_t states, TableInfo* info,
                    std::uint64_t max_bytes) {
  Reader r(path);
  const TableHeader h = parse_header(r);
  expect(r, h, TableFileKind::DenseV, states, 1);
  VTable v(states, h.initial_value, max_bytes);
  r.read_chunked(v.data(), v.size() * sizeof(float));
  r.verify_checksum();
  if (info) *info = h.info;
  return v;
}

SparseQTable load_sparse_q_table(const std::filesystem::path& path, std::uint32_t states,
                                 std::uint32_t actions, TableInfo* info, std::uint64_t max_bytes) {
  Reader r(path);
  const TableHeader h = parse_header(r);
  expect(r, h, TableFileKind::SparseQ, states, actions);
  // The payload is bounded by the file length checked in parse_header.
  const std::size_t record = 4 + 4 * static_cast<std::size_t>(actions);
  std::vector<char> payload(static_cast<std::size_t>(h.rows) * record);
  r.read_chunked(payload.data(), payload.size());
  r.verify_checksum();
  SparseQTable q(states, actions, h.initial_value, max_bytes);
  for (std::size_t i = 0; i < h.rows; ++i) {
    std::uint32_t s = 0;
    std::memcpy(&s, payload.data() + i * record, 4);
    if (s >= states) r.fail("corrupt payload: state " + std::to_string(s) + " out of range");
    if (q.contains(s)) r.fail("corrupt payload: state " + std::to_string(s) + " stored twice");
    std::memcpy(q.mutable_row(s), payload.data() + i * record + 4, record - 4);
  }
  if (info) *info = h.info;
  return q;
}

AnyQTable load_any_q_table(const std::filesystem::path& path, std::uint32_t states,
                           std::uint32_t actions, TableInfo* info, std::uint64_t max_bytes) {
  const TableHeader h = read_table_header(path);
  if (h.kind == TableFileKind::SparseQ)
    return load_sparse_q_table(path, states, actions, info, max_bytes);
  return load_q_table(path, states, actions, info, max_bytes);
}

}  // namespace pitch::learning

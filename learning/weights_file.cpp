// pitch::learning weights files: the byte layout of weights_file.h.
#include "learning/weights_file.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "learning/atomic_file.h"
#include "learning/input_file.h"
#include "learning/table_errors.h"
#include "learning/table_file.h"

namespace pitch::learning {
namespace {

constexpr char kMagic[7] = {'P', 'I', 'T', 'C', 'H', 'L', 'W'};  // and the version digit
constexpr std::size_t kHeader = 8 + 4 * 4 + 8;
constexpr std::size_t kChecksum = 8;

template <class T>
void put(std::string& out, T v) {
  static_assert(std::endian::native == std::endian::little, "little-endian hosts only");
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

template <class T>
T take(const std::string& in, std::size_t& at) {
  T v;
  std::memcpy(&v, in.data() + at, sizeof(T));
  at += sizeof(T);
  return v;
}

}  // namespace

void save_weights(const std::filesystem::path& path, const LinearSarsaLambda& learner,
                  std::uint64_t world_hash) {
  const TileCoder& c = learner.coder();
  std::string out(kMagic, sizeof kMagic);
  out += static_cast<char>('0' + kWeightsFormatVersion);
  put<std::uint32_t>(out, c.table_size());
  put<std::uint32_t>(out, static_cast<std::uint32_t>(c.tiles_per_point()));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(c.spec().num_actions));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(c.spec().num_variables));
  put<std::uint64_t>(out, world_hash);
  const Eigen::VectorXd& w = learner.weights();
  out.append(reinterpret_cast<const char*>(w.data()),
             static_cast<std::size_t>(w.size()) * sizeof(double));
  put<std::uint64_t>(out, fnv1a64(out.data(), out.size()));
  write_file_atomic(path, out);
}

std::uint64_t load_weights(const std::filesystem::path& path, LinearSarsaLambda& learner) {
  const auto fail = [&](const std::string& what) -> void {
    throw TableFileError(path.string(), what);
  };
  const TileCoder& c = learner.coder();
  const std::uint64_t expected =
      kHeader + static_cast<std::uint64_t>(c.table_size()) * sizeof(double) + kChecksum;
  std::string in;
  try {
    // The reader rule: a FIFO or device refused before opening, the size bounded by the world's
    // tile coding before a byte is allocated.
    in = read_input_file(path, expected);
  } catch (const InputFileError& e) {
    fail(e.reason() + (e.reason().find("bytes, more than") != std::string::npos
                           ? " (the weights of this world's tile coding)"
                           : ""));
  }
  if (in.size() < sizeof kMagic + 1 || std::memcmp(in.data(), kMagic, sizeof kMagic) != 0)
    fail("not a pitch weights file (magic PITCHLW" + std::to_string(kWeightsFormatVersion) + ")");
  const char version = in[sizeof kMagic];
  if (version != '0' + kWeightsFormatVersion)
    fail(std::string("weights format version ") +
         (version >= '1' && version <= '9' ? std::string(1, version) : "?") +
         ", this build reads version " + std::to_string(kWeightsFormatVersion) +
         (version == '1' ? " (version 1 has no checksum: train the run again)" : ""));
  if (in.size() < kHeader + kChecksum)
    fail("truncated: " + std::to_string(in.size()) + " bytes, shorter than the header");
  std::size_t at = sizeof kMagic + 1;
  const auto size = take<std::uint32_t>(in, at);
  const auto tiles = take<std::uint32_t>(in, at);
  const auto actions = take<std::uint32_t>(in, at);
  const auto variables = take<std::uint32_t>(in, at);
  const auto hash = take<std::uint64_t>(in, at);
  if (size != c.table_size() || tiles != static_cast<std::uint32_t>(c.tiles_per_point()) ||
      actions != static_cast<std::uint32_t>(c.spec().num_actions) ||
      variables != static_cast<std::uint32_t>(c.spec().num_variables))
    fail("weights of " + std::to_string(size) + " tiles (" + std::to_string(tiles) +
         " per point, " + std::to_string(actions) + " actions, " + std::to_string(variables) +
         " variables) do not fit the world's tile coding (" + std::to_string(c.table_size()) +
         ", " + std::to_string(c.tiles_per_point()) + ", " + std::to_string(c.spec().num_actions) +
         ", " + std::to_string(c.spec().num_variables) + ")");
  if (in.size() != expected)
    fail(std::to_string(in.size()) + " bytes, expected " + std::to_string(expected));
  std::size_t sum_at = in.size() - kChecksum;
  const auto stored = take<std::uint64_t>(in, sum_at);
  if (stored != fnv1a64(in.data(), in.size() - kChecksum)) fail("checksum mismatch (corrupt file)");
  Eigen::VectorXd w(static_cast<Eigen::Index>(size));
  std::memcpy(w.data(), in.data() + kHeader, static_cast<std::size_t>(size) * sizeof(double));
  for (Eigen::Index i = 0; i < w.size(); ++i)
    if (!std::isfinite(w[i])) fail("weight " + std::to_string(i) + " is not a finite number");
  learner.weights() = w;
  return hash;
}

}  // namespace pitch::learning

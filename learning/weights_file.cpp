// pitch::learning weights files: the byte layout of weights_file.h.
#include "learning/weights_file.h"

#include <bit>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "learning/atomic_file.h"
#include "learning/table_errors.h"

namespace pitch::learning {
namespace {

constexpr char kMagic[8] = {'P', 'I', 'T', 'C', 'H', 'L', 'W', '1'};
constexpr std::size_t kHeader = 8 + 4 * 4 + 8;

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
  put<std::uint32_t>(out, c.table_size());
  put<std::uint32_t>(out, static_cast<std::uint32_t>(c.tiles_per_point()));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(c.spec().num_actions));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(c.spec().num_variables));
  put<std::uint64_t>(out, world_hash);
  const Eigen::VectorXd& w = learner.weights();
  out.append(reinterpret_cast<const char*>(w.data()),
             static_cast<std::size_t>(w.size()) * sizeof(double));
  write_file_atomic(path, out);
}

std::uint64_t load_weights(const std::filesystem::path& path, LinearSarsaLambda& learner) {
  const auto fail = [&](const std::string& what) -> void {
    throw TableFileError(path.string(), what);
  };
  std::ifstream f(path, std::ios::binary);
  if (!f) fail("cannot open the weights file");
  const std::string in((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (in.size() < kHeader || std::memcmp(in.data(), kMagic, sizeof kMagic) != 0)
    fail("not a pitch weights file (magic PITCHLW1)");
  std::size_t at = sizeof kMagic;
  const auto size = take<std::uint32_t>(in, at);
  const auto tiles = take<std::uint32_t>(in, at);
  const auto actions = take<std::uint32_t>(in, at);
  const auto variables = take<std::uint32_t>(in, at);
  const auto hash = take<std::uint64_t>(in, at);
  const TileCoder& c = learner.coder();
  if (size != c.table_size() || tiles != static_cast<std::uint32_t>(c.tiles_per_point()) ||
      actions != static_cast<std::uint32_t>(c.spec().num_actions) ||
      variables != static_cast<std::uint32_t>(c.spec().num_variables))
    fail("weights of " + std::to_string(size) + " tiles (" + std::to_string(tiles) +
         " per point, " + std::to_string(actions) + " actions, " + std::to_string(variables) +
         " variables) do not fit the world's tile coding (" + std::to_string(c.table_size()) +
         ", " + std::to_string(c.tiles_per_point()) + ", " + std::to_string(c.spec().num_actions) +
         ", " + std::to_string(c.spec().num_variables) + ")");
  if (in.size() != kHeader + static_cast<std::size_t>(size) * sizeof(double))
    fail(std::to_string(in.size()) + " bytes, expected " +
         std::to_string(kHeader + static_cast<std::size_t>(size) * sizeof(double)));
  Eigen::VectorXd& w = learner.weights();
  std::memcpy(w.data(), in.data() + kHeader, static_cast<std::size_t>(size) * sizeof(double));
  return hash;
}

}  // namespace pitch::learning

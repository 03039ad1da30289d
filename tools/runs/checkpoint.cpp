#include "tools/runs/checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <set>

#include "tools/runs/errors.h"
#include "tools/runs/output_files.h"
#include "tools/runs/run_files.h"

namespace pitch::runs {
namespace fs = std::filesystem;
namespace {

constexpr const char* kFormat = "pitch-checkpoint";
constexpr int kVersion = 1;
constexpr char kVisitsMagic[8] = {'P', 'I', 'T', 'C', 'H', 'V', 'I', 'S'};

std::string generation_prefix(std::uint64_t episode) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "checkpoint-%09llu", static_cast<unsigned long long>(episode));
  return buf;
}

std::uint64_t parse_hex64(const std::string& s) {
  std::size_t used = 0;
  const std::uint64_t v = std::stoull(s, &used, 16);
  if (used != s.size() || s.empty()) throw std::invalid_argument("not a hex number: " + s);
  return v;
}

/// Makes the renames done in `dir` durable (best effort: some file systems refuse).
void sync_dir(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

template <class T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

template <class T>
T take(const std::string& in, std::size_t& at, const fs::path& path) {
  if (in.size() - at < sizeof(T)) throw InputError(path.string() + ": truncated visit counts");
  T v;
  std::memcpy(&v, in.data() + at, sizeof(T));
  at += sizeof(T);
  return v;
}

/// The keys of `visits` that may be non-zero: all of them for dense counters, the stored rows
/// of the entity's sparse Q table for hashed ones (only updated entries are ever counted).
template <class F>
void for_each_key(const learning::VisitCounts& visits, const learning::AnyQTable& q,
                  bool per_action, F&& f) {
  if (!visits.sparse()) {
    for (std::uint64_t k = 0; k < visits.size(); ++k) f(k);
    return;
  }
  const auto* sparse = std::get_if<learning::SparseQTable>(&q);
  if (!sparse) throw std::logic_error("hashed visit counts without a sparse table");
  const std::uint64_t actions = sparse->num_actions();
  for (std::size_t i = 0; i < sparse->stored_rows(); ++i) {
    const std::uint64_t s = sparse->stored_state(i);
    if (per_action) {
      for (std::uint64_t a = 0; a < actions; ++a) f(s * actions + a);
    } else {
      f(s);
    }
  }
}

void put_visits(std::string& out, const learning::VisitCounts& visits, const learning::AnyQTable& q,
                bool per_action) {
  std::string body;
  std::uint64_t n = 0;
  if (visits.size() > 0) {
    for_each_key(visits, q, per_action, [&](std::uint64_t key) {
      const std::uint64_t c = visits.count(key);
      if (c == 0) return;
      put<std::uint64_t>(body, key);
      put<std::uint32_t>(body, static_cast<std::uint32_t>(c));
      ++n;
    });
  }
  put<std::uint64_t>(out, visits.size());
  put<std::uint64_t>(out, n);
  out += body;
}

void take_visits(const std::string& in, std::size_t& at, learning::VisitCounts& visits,
                 const fs::path& path) {
  const auto size = take<std::uint64_t>(in, at, path);
  const auto n = take<std::uint64_t>(in, at, path);
  if (size != visits.size())
    throw InputError(path.string() + ": visit counts of " + std::to_string(size) +
                     " keys, the trainer has " + std::to_string(visits.size()));
  for (std::uint64_t i = 0; i < n; ++i) {
    const auto key = take<std::uint64_t>(in, at, path);
    const auto count = take<std::uint32_t>(in, at, path);
    if (key >= size || visits.count(key) != 0)
      throw InputError(path.string() + ": bad visit count entry");
    // VisitCounts has no setter: replaying the increments costs no more than training did.
    for (std::uint32_t c = 0; c < count; ++c) visits.increment(key);
  }
}

std::uint64_t hash_of(const std::string& bytes) {
  return learning::fnv1a64(bytes.data(), bytes.size());
}

std::string slurp(const fs::path& path) {
  try {
    return read_file(path);
  } catch (const InputError&) {
    throw InputError(path.string() + ": checkpoint file missing or unreadable");
  }
}

std::string q_name(const std::string& prefix, int i) {
  return prefix + ".q" + std::to_string(i) + ".qtable";
}

}  // namespace

void write_checkpoint(const fs::path& dir, learning::Trainer& trainer,
                      const learning::TableInfo& info, const CheckpointMeta& meta,
                      const std::string& metrics_csv) {
  const std::uint64_t episode = trainer.episode();
  const std::string prefix = generation_prefix(episode);
  std::vector<std::string> written;
  nlohmann::json files = nlohmann::json::array();
  auto record = [&](const std::string& name, const std::string& role) {
    written.push_back(name);
    const std::string bytes = read_file(dir / name);
    files.push_back({{"name", name},
                     {"role", role},
                     {"bytes", bytes.size()},
                     {"fnv1a64", hex64(hash_of(bytes))}});
  };
  try {
    for (int i = 0; i < trainer.num_entities(); ++i) {
      written.push_back(q_name(prefix, i));
      learning::save_table(dir / written.back(), trainer.q(i), info);
      written.pop_back();
      record(q_name(prefix, i), "q" + std::to_string(i));
      if (trainer.has_v()) {
        const std::string v = prefix + ".v" + std::to_string(i) + ".vtable";
        written.push_back(v);
        learning::save_table(dir / v, trainer.v(i), info);
        written.pop_back();
        record(v, "v" + std::to_string(i));
      }
    }
    std::string visits(kVisitsMagic, sizeof kVisitsMagic);
    put<std::uint32_t>(visits, 1);
    put<std::uint32_t>(visits, static_cast<std::uint32_t>(trainer.num_entities()));
    for (int i = 0; i < trainer.num_entities(); ++i) {
      put_visits(visits, trainer.q_visits(i), trainer.q(i), true);
      put_visits(visits, trainer.v_visits(i), trainer.q(i), false);
    }
    write_file_atomic(dir / (prefix + ".visits"), visits);
    record(prefix + ".visits", "visits");
    write_file_atomic(dir / (prefix + ".metrics.csv"), metrics_csv);
    record(prefix + ".metrics.csv", "metrics");

    const learning::TrainerState state = trainer.state();
    nlohmann::json rngs = nlohmann::json::array();
    for (const auto& r : state.rngs)
      rngs.push_back({hex64(r.s[0]), hex64(r.s[1]), hex64(r.s[2]), hex64(r.s[3])});
    const nlohmann::json manifest = {{"format", kFormat},
                                     {"version", kVersion},
                                     {"episode", state.episode},
                                     {"episodes", meta.episodes},
                                     {"total_steps", state.total_steps},
                                     {"rngs", rngs},
                                     {"successes", meta.successes},
                                     {"checkpoint_every", meta.checkpoint_every},
                                     {"world_hash", hex64(meta.world_hash)},
                                     {"options", meta.options},
                                     {"experiment", meta.experiment},
                                     {"files", files}};
    write_json(dir / kCheckpointFile, manifest);
  } catch (const std::exception& e) {
    std::error_code ec;
    for (const auto& name : written) fs::remove(dir / name, ec);
    const bool kept = has_checkpoint(dir);
    throw std::runtime_error("checkpoint at episode " + std::to_string(episode) +
                             " failed: " + e.what() +
                             (kept ? "; the previous checkpoint is kept (resume with pitch train "
                                     "--resume " +
                                         dir.string() + ")"
                                   : "; no checkpoint was written"));
  }
  sync_dir(dir);
  remove_checkpoint_files(dir, true);
}

bool has_checkpoint(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(dir / kCheckpointFile, ec);
}

Checkpoint read_checkpoint(const fs::path& dir) {
  const fs::path path = dir / kCheckpointFile;
  Checkpoint c;
  try {
    c.manifest = nlohmann::json::parse(slurp(path));
    const auto& m = c.manifest;
    if (m.at("format").get<std::string>() != kFormat)
      throw InputError(path.string() + ": not a pitch checkpoint");
    if (m.at("version").get<int>() != kVersion)
      throw InputError(path.string() + ": checkpoint version " + m.at("version").dump() +
                       " (this build reads " + std::to_string(kVersion) + ")");
    c.trainer.episode = m.at("episode").get<std::uint64_t>();
    c.trainer.total_steps = m.at("total_steps").get<std::uint64_t>();
    for (const auto& r : m.at("rngs")) {
      learning::Rng::State s{};
      for (int i = 0; i < 4; ++i) s.s[i] = parse_hex64(r.at(i).get<std::string>());
      c.trainer.rngs.push_back(s);
    }
    c.meta.episodes = m.at("episodes").get<std::uint64_t>();
    c.meta.successes = m.at("successes").get<std::uint64_t>();
    c.meta.checkpoint_every = m.at("checkpoint_every").get<std::uint64_t>();
    c.meta.world_hash = parse_hex64(m.at("world_hash").get<std::string>());
    c.meta.options = m.at("options");
    c.meta.experiment = m.at("experiment");
    for (const auto& f : m.at("files")) {
      const std::string name = f.at("name").get<std::string>();
      if (name.find('/') != std::string::npos || name.rfind("checkpoint-", 0) != 0)
        throw InputError(path.string() + ": bad file name " + name);
      const std::string bytes = slurp(dir / name);
      if (bytes.size() != f.at("bytes").get<std::uint64_t>() ||
          hex64(hash_of(bytes)) != f.at("fnv1a64").get<std::string>())
        throw InputError((dir / name).string() +
                         ": checkpoint file corrupt (size or hash mismatch)");
      if (f.at("role").get<std::string>() == "metrics") c.metrics_csv = bytes;
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string() + ": malformed checkpoint: " + e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError(path.string() + ": malformed checkpoint: " + e.what());
  } catch (const std::out_of_range& e) {
    throw InputError(path.string() + ": malformed checkpoint: " + e.what());
  }
  return c;
}

void restore_checkpoint(const fs::path& dir, const Checkpoint& checkpoint,
                        learning::Trainer& trainer) {
  const auto& config = trainer.config();
  if (checkpoint.trainer.rngs.size() != trainer.num_streams())
    throw InputError((dir / kCheckpointFile).string() + ": checkpoint of " +
                     std::to_string(checkpoint.trainer.rngs.size()) +
                     " random streams, the run has " + std::to_string(trainer.num_streams()));
  std::string visits_name;
  for (const auto& f : checkpoint.manifest.at("files")) {
    const std::string role = f.at("role").get<std::string>();
    const fs::path path = dir / f.at("name").get<std::string>();
    if (role == "visits") visits_name = path.string();
    if (role.size() < 2 || (role[0] != 'q' && role[0] != 'v') || role == "visits") continue;
    const int i = std::stoi(role.substr(1));
    if (i < 0 || i >= trainer.num_entities()) throw InputError(path.string() + ": bad entity");
    if (role[0] == 'q') {
      trainer.q(i) = learning::load_any_q_table(path, trainer.num_states(), trainer.num_actions(),
                                                nullptr, config.max_table_bytes);
    } else {
      trainer.v(i) =
          learning::load_v_table(path, trainer.num_states(), nullptr, config.max_table_bytes);
    }
  }
  if (visits_name.empty()) throw InputError((dir / kCheckpointFile).string() + ": no visit counts");
  const std::string in = slurp(visits_name);
  std::size_t at = 0;
  if (in.size() < sizeof kVisitsMagic ||
      std::memcmp(in.data(), kVisitsMagic, sizeof kVisitsMagic) != 0)
    throw InputError(visits_name + ": not a visit counts file");
  at = sizeof kVisitsMagic;
  if (take<std::uint32_t>(in, at, visits_name) != 1 ||
      take<std::uint32_t>(in, at, visits_name) !=
          static_cast<std::uint32_t>(trainer.num_entities()))
    throw InputError(visits_name + ": visit counts of another version or entity count");
  for (int i = 0; i < trainer.num_entities(); ++i) {
    take_visits(in, at, trainer.q_visits(i), visits_name);
    take_visits(in, at, trainer.v_visits(i), visits_name);
  }
  trainer.set_state(checkpoint.trainer);
}

void remove_checkpoint_files(const fs::path& dir, bool keep_current) {
  std::set<std::string> keep;
  if (keep_current && has_checkpoint(dir)) {
    try {
      const auto m = nlohmann::json::parse(read_file(dir / kCheckpointFile));
      for (const auto& f : m.at("files")) keep.insert(f.at("name").get<std::string>());
      keep.insert(kCheckpointFile);
    } catch (const std::exception&) {
      return;  // never delete anything next to a checkpoint.json we cannot read
    }
  }
  std::error_code ec;
  if (!keep_current) fs::remove(dir / kCheckpointFile, ec);  // first: no manifest of a gap
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const bool ours = name.rfind("checkpoint", 0) == 0 || name.find(".tmp.") != std::string::npos;
    if (ours && !keep.count(name)) fs::remove(entry.path(), ec);
  }
  sync_dir(dir);
}

}  // namespace pitch::runs

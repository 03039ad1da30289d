#include "tools/runs/checkpoint.h"

#include <charconv>
#include <cstdio>
#include <cstring>
#include <set>

#include "learning/atomic_file.h"
#include "learning/learner_defaults.h"
#include "learning/table_errors.h"
#include "learning/weights_file.h"
#include "tools/runs/errors.h"
#include "tools/runs/output_files.h"
#include "tools/runs/run_files.h"
#include "worlds/world.h"

namespace pitch::runs {
namespace fs = std::filesystem;
namespace {

constexpr const char* kFormat = "pitch-checkpoint";
constexpr int kVersion = 3;  // 2: the /checksum field; 3: state visits in the visits file
/// Stated limits, checked before anything is allocated for them.
constexpr std::uint64_t kMaxCheckpointJsonBytes = 64ull << 20;
constexpr std::uint64_t kMaxEntities = 4096;
constexpr auto kMaxEpisodes = static_cast<std::uint64_t>(learning::kMaxEpisodes);
constexpr std::size_t kMaxEpisodeList = 4096;
constexpr char kVisitsMagic[8] = {'P', 'I', 'T', 'C', 'H', 'V', 'I', 'S'};
/// 2: each table's state visits follow its Q and V visit counts.
constexpr std::uint32_t kVisitsVersion = 2;

std::string generation_prefix(std::uint64_t episode) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "checkpoint-%09llu", static_cast<unsigned long long>(episode));
  return buf;
}

/// The checksum of checkpoint.json: FNV-1a 64 of its compact dump without /checksum (keys
/// sorted, so the dump is canonical).
std::string checksum_of(nlohmann::json manifest) {
  manifest.erase("checksum");
  const std::string text = manifest.dump();
  return hex64(learning::fnv1a64(text.data(), text.size()));
}

[[noreturn]] void bad(const fs::path& path, const std::string& pointer, const std::string& why) {
  throw InputError(path.string() + ": " + pointer + ": " + why);
}

const nlohmann::json& field(const nlohmann::json& j, const char* key, const fs::path& path,
                            const std::string& at) {
  if (!j.is_object() || !j.contains(key)) bad(path, at + "/" + key, "missing");
  return j[key];
}

std::uint64_t get_u64(const nlohmann::json& j, const char* key, std::uint64_t max,
                      const fs::path& path, const std::string& at = "") {
  const nlohmann::json& v = field(j, key, path, at);
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0))
    bad(path, at + "/" + key, "must be a non-negative integer");
  const auto x = v.get<std::uint64_t>();
  if (x > max)
    bad(path, at + "/" + key, std::to_string(x) + " is over the limit " + std::to_string(max));
  return x;
}

std::string get_string(const nlohmann::json& j, const char* key, std::size_t max,
                       const fs::path& path, const std::string& at = "") {
  const nlohmann::json& v = field(j, key, path, at);
  if (!v.is_string()) bad(path, at + "/" + key, "must be a string");
  if (v.get_ref<const std::string&>().size() > max)
    bad(path, at + "/" + key, "longer than " + std::to_string(max) + " bytes");
  return v.get<std::string>();
}

std::uint64_t parse_hex64(const nlohmann::json& v, const fs::path& path, const std::string& at) {
  if (!v.is_string()) bad(path, at, "must be a string of 16 hex digits");
  const std::string& s = v.get_ref<const std::string&>();
  const std::optional<std::uint64_t> x = runs::parse_hex64(s);
  if (!x) bad(path, at, "'" + s.substr(0, 40) + "' is not 16 hex digits");
  return *x;
}

/// "q3" -> 3 for roles q<i> / v<i> / w<i> (linear team learner i's weights); -1 otherwise.
int role_entity(const std::string& role) {
  if (role.size() < 2 || (role[0] != 'q' && role[0] != 'v' && role[0] != 'w')) return -1;
  int i = -1;
  const auto [ptr, ec] = std::from_chars(role.data() + 1, role.data() + role.size(), i);
  if (ec != std::errc() || ptr != role.data() + role.size() || i < 0) return -1;
  return i;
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

/// Counters written by their own non-zero list (state visits: hashed ones are not keyed by the
/// table's stored rows).
void put_counts(std::string& out, const learning::VisitCounts& counts) {
  const auto nonzero = counts.nonzero();
  put<std::uint64_t>(out, counts.size());
  put<std::uint64_t>(out, nonzero.size());
  for (const auto& [key, c] : nonzero) {
    put<std::uint64_t>(out, key);
    put<std::uint32_t>(out, c);
  }
}

void take_visits(const std::string& in, std::size_t& at, learning::VisitCounts& visits,
                 std::uint64_t max_total, const fs::path& path) {
  const auto size = take<std::uint64_t>(in, at, path);
  const auto n = take<std::uint64_t>(in, at, path);
  if (size != visits.size())
    throw InputError(path.string() + ": visit counts of " + std::to_string(size) +
                     " keys, the trainer has " + std::to_string(visits.size()));
  if (n > (in.size() - at) / 12)
    throw InputError(path.string() + ": " + std::to_string(n) +
                     " visit count entries, more than the file holds");
  std::uint64_t total = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    const auto key = take<std::uint64_t>(in, at, path);
    const auto count = take<std::uint32_t>(in, at, path);
    if (key >= size || visits.count(key) != 0)
      throw InputError(path.string() + ": bad visit count entry");
    total += count;
    if (total > max_total)
      throw InputError(path.string() + ": more visits than the checkpoint's decisions (" +
                       std::to_string(max_total) + ")");
    visits.set(key, count);  // at once: a crafted count of 2^32-1 must not replay increments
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
    // One file per table, named after its first actor (a shared table is saved once).
    for (int t = 0; t < trainer.num_tables(); ++t) {
      const int i = trainer.table_owner(t);
      learning::TableInfo table_info = info;
      table_info.actors = static_cast<std::uint32_t>(trainer.table_actors(t));
      written.push_back(q_name(prefix, i));
      learning::save_table(dir / written.back(), trainer.table(t), table_info);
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
    if (trainer.linear()) {
      // The linear learner's weights (its traces are 0 at an episode boundary).
      const std::string w = prefix + ".weights.lweights";
      written.push_back(w);
      learning::save_weights(dir / w, trainer.linear_learner(), meta.world_hash);
      written.pop_back();
      record(w, "weights");
    }
    // Every linear team learner's weights (one per team when shared; its actors' traces are 0
    // at an episode boundary).
    for (int i = 0; i < trainer.num_team_learners(); ++i) {
      const std::string w = prefix + ".w" + std::to_string(i) + ".lweights";
      written.push_back(w);
      learning::save_weights(dir / w, trainer.team_learner(i), meta.world_hash);
      written.pop_back();
      record(w, "w" + std::to_string(i));
    }
    std::string visits(kVisitsMagic, sizeof kVisitsMagic);
    put<std::uint32_t>(visits, kVisitsVersion);
    put<std::uint32_t>(visits, static_cast<std::uint32_t>(trainer.num_tables()));
    for (int t = 0; t < trainer.num_tables(); ++t) {
      const int i = trainer.table_owner(t);
      put_visits(visits, trainer.table_visits(t), trainer.table(t), true);
      put_visits(visits, trainer.v_visits(i), trainer.table(t), false);
      put_counts(visits, trainer.state_visits(t));
    }
    write_file_atomic(dir / (prefix + ".visits"), visits);
    record(prefix + ".visits", "visits");
    write_file_atomic(dir / (prefix + ".metrics.csv"), metrics_csv);
    record(prefix + ".metrics.csv", "metrics");

    const learning::TrainerState state = trainer.state();
    nlohmann::json rngs = nlohmann::json::array();
    for (const auto& r : state.rngs)
      rngs.push_back({hex64(r.s[0]), hex64(r.s[1]), hex64(r.s[2]), hex64(r.s[3])});
    nlohmann::json manifest = {{"format", kFormat},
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
    manifest["checksum"] = checksum_of(manifest);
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
  remove_checkpoint_files(dir, true);
}

bool has_checkpoint(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(dir / kCheckpointFile, ec);
}

namespace {

/// checkpoint.json read, parsed and checked as a whole: a pitch checkpoint of this version
/// whose checksum matches its content.
nlohmann::json read_checkpoint_json(const fs::path& path) {
  std::string text;
  try {
    text = read_file(path, kMaxCheckpointJsonBytes);
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + " (checkpoint missing, unreadable or too large)");
  }
  nlohmann::json m;
  try {
    m = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string() + ": malformed checkpoint (not JSON): " + e.what());
  }
  if (!m.is_object()) bad(path, "/", "a checkpoint is a JSON object");
  if (!m.contains("format") || m["format"] != kFormat)
    bad(path, "/format", "not a pitch checkpoint");
  if (!m.contains("version") || m["version"] != kVersion)
    bad(path, "/version",
        "checkpoint version " + (m.contains("version") ? m["version"].dump() : "none") +
            " (this build reads " + std::to_string(kVersion) + ")");
  const std::string sum = get_string(m, "checksum", 16, path);
  if (sum != checksum_of(m))
    bad(path, "/checksum",
        sum + " does not match the file's content (" + checksum_of(m) +
            "): checkpoint.json was changed or corrupted; resume refused");
  return m;
}

/// The counters, the world hash, every entity's Rng state, the options and the experiment's
/// state, each within its stated limit.
void read_checkpoint_state(const nlohmann::json& m, const fs::path& path, Checkpoint& c) {
  c.meta.episodes = get_u64(m, "episodes", kMaxEpisodes, path);
  c.trainer.episode = get_u64(m, "episode", c.meta.episodes, path);
  c.trainer.total_steps = get_u64(m, "total_steps", UINT64_MAX / 4, path);
  c.meta.successes = get_u64(m, "successes", c.trainer.episode, path);
  c.meta.checkpoint_every = get_u64(m, "checkpoint_every", kMaxEpisodes, path);
  c.meta.world_hash = parse_hex64(field(m, "world_hash", path, ""), path, "/world_hash");
  const nlohmann::json& rngs = field(m, "rngs", path, "");
  if (!rngs.is_array() || rngs.empty()) bad(path, "/rngs", "must be a non-empty list");
  if (rngs.size() > kMaxEntities)
    bad(path, "/rngs",
        std::to_string(rngs.size()) + " entities, over the limit " + std::to_string(kMaxEntities));
  for (std::size_t k = 0; k < rngs.size(); ++k) {
    const std::string at = "/rngs/" + std::to_string(k);
    if (!rngs[k].is_array() || rngs[k].size() != 4) bad(path, at, "must be 4 hex strings");
    learning::Rng::State st{};
    for (std::size_t i = 0; i < 4; ++i)
      st.s[i] = parse_hex64(rngs[k][i], path, at + "/" + std::to_string(i));
    c.trainer.rngs.push_back(st);
  }
  c.meta.options = field(m, "options", path, "");
  (void)get_string(c.meta.options, "record_episodes", kMaxEpisodeList, path, "/options");
  if (!field(c.meta.options, "record_strict", path, "/options").is_boolean())
    bad(path, "/options/record_strict", "must be true or false");
  (void)get_u64(c.meta.options, "placements", static_cast<std::uint64_t>(worlds::kMaxPlacements),
                path, "/options");
  c.meta.experiment = field(m, "experiment", path, "");
}

/// Every file the checkpoint names: a checkpoint-* name, a known role, no repeats, the stated
/// size and hash; the metrics text kept. Then the roles a checkpoint cannot lack.
void check_checkpoint_files(const fs::path& dir, const nlohmann::json& m, const fs::path& path,
                            Checkpoint& c) {
  const nlohmann::json& files = field(m, "files", path, "");
  if (!files.is_array() || files.size() > 2 * kMaxEntities + 2)
    bad(path, "/files",
        "must be a list of at most " + std::to_string(2 * kMaxEntities + 2) + " files");
  std::set<std::string> names, roles;
  for (std::size_t k = 0; k < files.size(); ++k) {
    const std::string at = "/files/" + std::to_string(k);
    const std::string name = get_string(files[k], "name", 128, path, at);
    const std::string role = get_string(files[k], "role", 16, path, at);
    const std::uint64_t bytes = get_u64(files[k], "bytes", std::uint64_t{1} << 40, path, at);
    const std::uint64_t hash =
        parse_hex64(field(files[k], "fnv1a64", path, at), path, at + "/fnv1a64");
    if (name.find('/') != std::string::npos || name.rfind("checkpoint-", 0) != 0 ||
        name.find("..") != std::string::npos)
      bad(path, at + "/name", "bad file name " + name);
    if (role != "visits" && role != "metrics" && role != "weights" &&
        (role_entity(role) < 0 || role_entity(role) >= static_cast<int>(kMaxEntities)))
      bad(path, at + "/role",
          "'" + role + "' is not visits, metrics, weights, q<i>, v<i> or w<i> (i < 4096)");
    if (!names.insert(name).second || !roles.insert(role).second)
      bad(path, at, "repeats a file name or role");
    std::error_code ec;
    const auto size = fs::file_size(dir / name, ec);
    if (ec) throw InputError((dir / name).string() + ": checkpoint file missing or unreadable");
    if (size != bytes)
      throw InputError((dir / name).string() + ": checkpoint file corrupt (" +
                       std::to_string(size) + " bytes, checkpoint.json says " +
                       std::to_string(bytes) + ")");
    const std::string content = slurp(dir / name);
    if (hash_of(content) != hash)
      throw InputError((dir / name).string() + ": checkpoint file corrupt (size or hash mismatch)");
    if (role == "metrics") c.metrics_csv = content;
  }
  for (const char* role : {"visits", "metrics"})
    if (!roles.count(role)) bad(path, "/files", std::string("no file of role ") + role);
  // A tabular run's first table, a linear run's weights or a linear team run's first learner's
  // (checked against the run by restore_checkpoint).
  if (!roles.count("q0") && !roles.count("weights") && !roles.count("w0"))
    bad(path, "/files",
        "no file of role q0 (a table), weights (a linear learner) or w0 (a linear team learner)");
}

}  // namespace

Checkpoint read_checkpoint(const fs::path& dir) {
  const fs::path path = dir / kCheckpointFile;
  Checkpoint c;
  c.manifest = read_checkpoint_json(path);
  read_checkpoint_state(c.manifest, path, c);
  check_checkpoint_files(dir, c.manifest, path, c);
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
  bool has_weights = false;
  int team_weights = 0;
  for (const auto& f : checkpoint.manifest.at("files")) {
    const std::string role = f.at("role").get<std::string>();
    const fs::path path = dir / f.at("name").get<std::string>();
    if (role == "visits") visits_name = path.string();
    if (role == "weights") {
      if (!trainer.linear())
        throw InputError((dir / kCheckpointFile).string() +
                         ": /files: weights of a linear learner, the run learns tables");
      try {
        if (learning::load_weights(path, trainer.linear_learner()) != checkpoint.meta.world_hash)
          throw InputError(path.string() + ": weights of another world (world hash differs)");
      } catch (const learning::TableFileError& e) {
        throw InputError(e.what());
      }
      has_weights = true;
      continue;
    }
    if (role[0] == 'w') {
      const int i = role_entity(role);  // checked by read_checkpoint
      if (i >= trainer.num_team_learners())
        throw InputError((dir / kCheckpointFile).string() + ": /files: role " + role +
                         " names no linear team learner of the run (it has " +
                         std::to_string(trainer.num_team_learners()) + ")");
      try {
        if (learning::load_weights(path, trainer.team_learner(i)) != checkpoint.meta.world_hash)
          throw InputError(path.string() + ": weights of another world (world hash differs)");
      } catch (const learning::TableFileError& e) {
        throw InputError(e.what());
      }
      ++team_weights;
      continue;
    }
    if (role.size() < 2 || (role[0] != 'q' && role[0] != 'v') || role == "visits") continue;
    const int i = role_entity(role);  // checked by read_checkpoint
    if (trainer.num_tables() == 0)
      throw InputError((dir / kCheckpointFile).string() + ": /files: role " + role +
                       " is a table, the run learns a linear learner");
    if (i < 0 || i >= trainer.num_entities())
      throw InputError((dir / kCheckpointFile).string() + ": /files: role " + role +
                       " names no entity of the run (it has " +
                       std::to_string(trainer.num_entities()) + ")");
    if (role[0] == 'q') {
      trainer.q(i) = learning::load_any_q_table(path, trainer.num_states(), trainer.num_actions(),
                                                nullptr, config.max_table_bytes);
    } else {
      trainer.v(i) =
          learning::load_v_table(path, trainer.num_states(), nullptr, config.max_table_bytes);
    }
  }
  if (visits_name.empty()) throw InputError((dir / kCheckpointFile).string() + ": no visit counts");
  if (trainer.linear() && !has_weights)
    throw InputError((dir / kCheckpointFile).string() +
                     ": /files: no weights, the run learns a linear learner");
  if (team_weights != trainer.num_team_learners())
    throw InputError((dir / kCheckpointFile).string() + ": /files: weights of " +
                     std::to_string(team_weights) + " linear team learners, the run has " +
                     std::to_string(trainer.num_team_learners()));
  // Each decision of any entity updates a table entry at most once per entity.
  const std::uint64_t max_total = 2 * checkpoint.trainer.total_steps + 16;
  const std::string in = slurp(visits_name);
  std::size_t at = 0;
  if (in.size() < sizeof kVisitsMagic ||
      std::memcmp(in.data(), kVisitsMagic, sizeof kVisitsMagic) != 0)
    throw InputError(visits_name + ": not a visit counts file");
  at = sizeof kVisitsMagic;
  if (take<std::uint32_t>(in, at, visits_name) != kVisitsVersion ||
      take<std::uint32_t>(in, at, visits_name) != static_cast<std::uint32_t>(trainer.num_tables()))
    throw InputError(visits_name + ": visit counts of another version or table count");
  for (int t = 0; t < trainer.num_tables(); ++t) {
    take_visits(in, at, trainer.table_visits(t), max_total, visits_name);
    take_visits(in, at, trainer.v_visits(trainer.table_owner(t)), max_total, visits_name);
    take_visits(in, at, trainer.state_visits(t), max_total, visits_name);
  }
  if (at != in.size()) throw InputError(visits_name + ": bytes after the last visit counts");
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
    // A kill during a write in a subdirectory (trajectories/) leaves its temporary there.
    if (entry.is_directory(ec))
      for (const auto& sub : fs::directory_iterator(entry.path(), ec))
        if (learning::is_atomic_temporary(sub.path().filename().string()))
          fs::remove(sub.path(), ec);
  }
  learning::sync_directory(dir);  // the removals too
}

}  // namespace pitch::runs

#include "tools/runs/experiment.h"

#include <algorithm>
#include <charconv>

#include "tools/runs/errors.h"
#include "tools/runs/kinds.h"

namespace pitch::runs {

std::unique_ptr<Experiment> make_experiment(const worlds::World& world,
                                            const ExperimentOptions& options) {
  std::unique_ptr<Experiment> e = kind_spec(world.kind).make(world, options);
  if (!e)
    throw InputError(world.path +
                     ": the world has no experiment section to train on (try pitch simulate)");
  return e;
}

std::vector<std::uint64_t> parse_episode_list(const std::string& list, std::uint64_t total,
                                              bool drop_past_end) {
  std::vector<std::uint64_t> out;
  if (list == "all") {
    for (std::uint64_t e = 1; e <= total; ++e) out.push_back(e);
    return out;
  }
  if (list == "none" || list.empty()) return out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string part = list.substr(start, comma - start);
    std::uint64_t e = 0;
    if (part == "last") {
      e = total;
    } else {
      const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), e);
      if (ec != std::errc() || ptr != part.data() + part.size() || e == 0)
        throw InputError("episode list '" + list + "': '" + part +
                         "' is not an episode number (1-based), 'last', 'all' or 'none'");
    }
    if (e > total && drop_past_end) {
      start = comma + 1;
      continue;
    }
    if (e > total)
      throw InputError("episode list '" + list + "': episode " + std::to_string(e) +
                       " is past the last (" + std::to_string(total) + ")");
    if (std::find(out.begin(), out.end(), e) == out.end()) out.push_back(e);
    start = comma + 1;
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::uint64_t state_count(const nlohmann::json& state, const char* key) {
  const std::string at = std::string("/experiment/") + key;
  if (!state.is_object() || !state.contains(key))
    throw InputError(at + ": missing from the checkpoint state");
  const nlohmann::json& v = state[key];
  const bool whole =
      v.is_number_unsigned() || (v.is_number_integer() && v.get<std::int64_t>() >= 0);
  if (!whole || v.get<std::uint64_t>() > (std::uint64_t{1} << 53))
    throw InputError(at + ": expected a whole number from 0 to 2^53, not " + v.dump());
  return v.get<std::uint64_t>();
}

}  // namespace pitch::runs

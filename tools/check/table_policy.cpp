#include "tools/check/table_policy.h"

#include <limits>
#include <variant>

#include "learning/table_file.h"
#include "tools/check/file_guard.h"

namespace pitch::check {

std::vector<std::pair<std::uint64_t, int>> greedy_actions(const learning::AnyQTable& any) {
  std::vector<std::pair<std::uint64_t, int>> out;
  std::visit(
      [&](const auto& q) {
        const float initial = q.initial_value();
        for (std::uint32_t s = 0; s < q.num_states(); ++s) {
          const float* row = q.row(s);
          bool updated = false;
          int best = 0;
          for (std::uint32_t a = 0; a < q.num_actions(); ++a) {
            updated = updated || row[a] != initial;
            if (row[a] > row[best]) best = static_cast<int>(a);
          }
          if (updated) out.emplace_back(s, best);
        }
      },
      any);
  return out;
}

learning::AnyQTable load_run_table(const std::filesystem::path& file, std::uint64_t states,
                                   std::uint64_t actions) {
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint32_t>::max();
  // A FIFO or a device would block the reader or never end.
  if (const std::string p = input_file_problem(file); !p.empty())
    throw learning::TableFileError(file.string(), p + " (a table is a regular file)");
  if (states == 0 || actions == 0 || states > kMax || actions > kMax)
    throw learning::TableFileError(
        file.string(), "no table of " + std::to_string(states) + " x " + std::to_string(actions));
  return learning::load_any_q_table(file, static_cast<std::uint32_t>(states),
                                    static_cast<std::uint32_t>(actions));
}

}  // namespace pitch::check

#include "agents/shoot_eval.h"

#include <stdexcept>
#include <variant>

#include "learning/policy.h"
#include "learning/seed_streams.h"

namespace pitch::agents {

ShootEvaluation evaluate_shooter(ShootEnv& env, ShooterPolicy policy, const learning::AnyQTable* q,
                                 int episodes, std::uint64_t seed) {
  if (policy == ShooterPolicy::kGreedy && !q)
    throw std::invalid_argument("evaluate_shooter: the greedy policy needs a Q table");
  ShootEvaluation out;
  out.episodes = static_cast<std::uint64_t>(episodes);
  double shots = 0, time = 0;
  for (int i = 0; i < episodes; ++i) {
    learning::Rng place(
        learning::derive_seed(seed, learning::kFirstEpisodeStream + static_cast<std::uint64_t>(i)));
    learning::Rng draws(learning::derive_seed(
        seed, learning::shoot_draw_stream(static_cast<std::uint64_t>(episodes),
                                          static_cast<std::uint64_t>(i))));
    std::uint32_t s = env.reset(place);
    for (;;) {
      std::uint32_t a = 0;
      switch (policy) {
        case ShooterPolicy::kGreedy:
          a = std::visit(
              [&](const auto& t) { return learning::argmax_random_tie(t.row(s), 5, draws); }, *q);
          break;
        case ShooterPolicy::kRandom:
          a = static_cast<std::uint32_t>(draws.below(5));
          break;
        case ShooterPolicy::kScripted:
          a = env.scripted_action();
          break;
      }
      const learning::Step st = env.step(a, draws);
      s = st.next_state;
      if (st.terminal || st.truncated) break;
    }
    const ShootEpisode& e = env.episode();
    out.goals += e.goal;
    out.saves += e.save;
    out.timeouts += e.timeout;
    shots += e.shots;
    if (e.goal) time += e.time;
  }
  out.goal_rate = episodes ? static_cast<double>(out.goals) / episodes : 0.0;
  out.mean_shots = episodes ? shots / episodes : 0.0;
  out.mean_time_to_goal = out.goals ? time / out.goals : 0.0;
  return out;
}

}  // namespace pitch::agents

// A two-state chain for hand-computed tests: state 0 --(any action)--> state 1 with reward
// 1 + action, state 1 --(any action)--> terminal with reward 2 + action.
#pragma once

#include "learning/environment.h"

namespace pitch::learning::testing {

/// The two-state chain described above, with `actions` actions.
class TwoStateChain : public Environment {
 public:
  explicit TwoStateChain(std::uint32_t actions = 2) : actions_(actions) {}
  std::uint32_t num_states() const override { return 2; }
  std::uint32_t num_actions() const override { return actions_; }
  std::uint32_t reset(Rng&) override {
    s_ = 0;
    return s_;
  }
  Step step(std::uint32_t action, Rng&) override {
    Step st;
    st.reward = (s_ == 0 ? 1.0 : 2.0) + action;
    st.terminal = s_ == 1;
    st.success = st.terminal;
    s_ = 1;
    st.next_state = 1;
    return st;
  }
  void episode_metrics(Metrics& out) const override { out.emplace_back("last_state", s_); }
  std::vector<std::string> metric_names() const override { return {"last_state"}; }

 private:
  std::uint32_t actions_;
  std::uint32_t s_ = 0;
};

}  // namespace pitch::learning::testing

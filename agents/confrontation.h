// pitch::agents multi-agent confrontation (DESIGN.md sections 3 and 5): two teams on the physics.
// The home team learns; the away team is scripted (chasers that push the ball toward the home
// goal, its last robot a keeper-like defender; wheel speeds scaled by `opponent_skill`) or
// learns too (head to head). Every decision epoch lasts `epoch_time` for all robots at once.
//
// Learner state (per robot): own area x ball area on a coarse grid (cols x rows + 2 goals),
// possession flag {me, teammate, opponent, free}, role (only those the team size has: attacker
// alone for 1 robot, attacker and defender for 2, attacker, supporter, defender for 3 or more):
// areas^2 * 4 * roles states (6 x 4 grid, 2v2: 26^2 * 4 * 2 = 5,408). Actions: the five grid moves;
// when the robot itself holds the ball, the five possession actions of shoot.h instead. Roles: each
// epoch the team's robot nearest the ball is attacker, the farthest defender, the rest supporters;
// the current attacker keeps its role unless another is nearer by more than `role_hysteresis`
// metres.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agents/area_grid.h"
#include "agents/goalkeeper.h"
#include "agents/scripted_drivers.h"
#include "agents/shoot_actions.h"
#include "agents/team_features.h"
#include "agents/with_ball.h"
#include "learning/algorithm.h"
#include "learning/multi_agent_environment.h"
#include "learning/rng.h"
#include "learning/rollout.h"
#include "sim/match.h"

namespace pitch::agents {

/// Actions of every team-play learner (grid moves or with-ball actions, five either way).
inline constexpr std::uint32_t kTeamActions = 5;

/// Roles of a team's robots.
enum class Role : std::uint8_t { kAttacker = 0, kSupporter = 1, kDefender = 2 };

/// Reward terms (each logged per episode, summed over the home learners).
struct ConfrontationRewards {
  double goal = 10.0;                ///< every learner of the scoring team
  double conceded = -10.0;           ///< every learner of the team scored against
  double steal = 2.0;                ///< every learner of the team that stole the ball
  double lost = -2.0;                ///< every learner of the team the ball was stolen from
  double attacker_progress = 1.0;    ///< the attacker, per metre the ball moved toward its target
  double defender_goal_side = 0.05;  ///< the defender, per epoch it is between ball and own goal
  double step = -0.01;               ///< every learner, every epoch
  double possession = 0.0;  ///< every learner of the team holding the ball at the epoch's end

  friend bool operator==(const ConfrontationRewards&, const ConfrontationRewards&) = default;
};

/// The confrontation experiment.
struct ConfrontationDef {
  int team_size = 2;              ///< robots per team (2 or 3)
  GridDef grid{6, 4};             ///< the learners' coarse area grid
  EpochDef epoch{0.3, 1.0, 0.1};  ///< grid-move tolerance (timeout capped by epoch_time)
  double epoch_time = 0.4;        ///< length of every decision epoch, s
  double role_hysteresis = 0.1;   ///< m
  /// What a learner's move into the ball's area does once behind the ball: collect it (stop
  /// touching it, so it gets the ball and its with-ball actions) or push it on toward the goal.
  ChaseStyle chase = ChaseStyle::kCollect;
  /// Without the ball, action 3 (the move toward the robot's own goal) guards the goal instead:
  /// the robot runs the scripted keeper's controller (`keeper`) on its own goal line.
  bool guard = false;
  int max_decisions = 150;       ///< epochs per episode
  bool opponent_learns = false;  ///< head to head: the away team learns too
  /// Head to head: the away team's algorithm.
  learning::Algorithm opponent_algo = learning::Algorithm::Sarsa;
  double opponent_skill = 0.5;                ///< scripted opponents' wheel-speed scale, (0, 1]
  GoalkeeperDef keeper{0.4, 0.3, 0.05, 8.0};  ///< the scripted team's defender
  BallActionDef actions;
  /// Tuning of the with-ball actions of learners whose robots have a dribbler.
  WithBallDef with_ball;
  ConfrontationRewards rewards;
  /// learning.algo sarsa-lambda: the tile coding of the continuous features (team_features.h).
  TeamTiles tiles;
  /// learning.algo sarsa-lambda: one learner per team (shared weights; each robot its own traces)
  /// rather than one per robot.
  bool shared_learner = true;
  int eval_episodes = 20;  ///< K greedy evaluation episodes after training (and at checkpoints)
  int checkpoints = 5;     ///< evaluation points spread evenly over training

  friend bool operator==(const ConfrontationDef&, const ConfrontationDef&) = default;
};

/// Throws std::invalid_argument for a bad definition.
void validate(const ConfrontationDef& def);

/// The possession flag of a robot's state.
enum class PossessionFlag : std::uint8_t { kMe = 0, kTeammate = 1, kOpponent = 2, kFree = 3 };

/// Number of roles a team of `team_size` robots can have: 1 (attacker) for one robot, 2
/// (attacker, defender) for two, 3 (attacker, supporter, defender) for three or more.
int confrontation_roles(int team_size);
/// The state index of (own area, ball area, flag, role) on `grid` for a team of `team_size`
/// (only the roles that team size can have are numbered). Throws std::invalid_argument for a
/// role the team size cannot have.
std::uint32_t confrontation_state(const AreaGrid& grid, int team_size, int own_area, int ball_area,
                                  PossessionFlag flag, Role role);
/// Number of learner states on `grid` for a team of `team_size`: areas^2 x 4 x roles.
std::uint32_t confrontation_states(const AreaGrid& grid, int team_size);
/// Roles of one team's robots (indices `robots` into state.robots) by distance to the ball,
/// keeping `previous` attacker unless another is nearer by more than `hysteresis`.
std::vector<Role> assign_roles(const sim::MatchState& state, const std::vector<int>& robots,
                               const std::vector<Role>& previous, double hysteresis);

/// Counters of one episode.
struct ConfrontationEpisode {
  std::uint64_t decisions = 0;
  std::uint64_t physics_steps = 0;
  std::array<int, 2> goals{};
  std::array<int, 2> role_switches{};
  std::array<std::uint64_t, 2> learner_decisions{};    ///< per team: decisions of its learners
  std::array<std::uint64_t, 2> with_ball_decisions{};  ///< of those, taken holding the ball
  std::array<double, 2> reward{};                      ///< summed over each team's learners
  std::vector<std::pair<std::string, double>> reward_terms;  ///< home team, per term
  bool done = false;
};

/// The two-team environment. Robots 0..n-1 are home, n..2n-1 away. As a
/// learning::MultiAgentEnvironment its agents are the learners() (agent k = learners()[k], team 0
/// home, 1 away); an episode ends for all at once, truncated (epochs never end in a terminal
/// state: the time limit bootstraps from the next state).
class ConfrontationEnv : public learning::MultiAgentEnvironment {
 public:
  /// Builds the match (teams resized to def.team_size, kick-off resets after goals).
  ConfrontationEnv(const sim::WorldDef& world, const ConfrontationDef& def, int record_every = 0);
  /// Number of learner states.
  std::uint32_t num_states() const override { return states_; }
  /// kTeamActions.
  std::uint32_t num_actions() const override { return kTeamActions; }
  /// Number of learners.
  int num_agents() const override { return static_cast<int>(learners_.size()); }
  /// 0 for home learners, 1 for away learners.
  int team(int agent) const override {
    return learners_[static_cast<std::size_t>(agent)] < n_ ? 0 : 1;
  }
  /// Starts an episode (reset(rng)) and writes every learner's state.
  void reset(learning::Rng& rng, std::span<std::uint32_t> states) override;
  /// One epoch (step(actions, rewards)); every Step is truncated when the episode ended.
  void step(std::span<const std::uint32_t> actions, learning::Rng& rng,
            std::span<learning::Step> steps) override;
  /// possession_ratio_home/away, steal_ratio_home/away, goals_home/away, role_switches_home,
  /// return_home, physics_steps, with_ball_decisions (home learners' decisions taken in a
  /// with-ball state, possession flag "me"), with_ball_share (their share of the home learners'
  /// decisions), then the home team's reward terms.
  void episode_metrics(learning::Metrics& out) const override;
  /// The names episode_metrics() appends.
  std::vector<std::string> metric_names() const override;
  /// team_feature_count(team_size): the continuous state of the linear learners.
  int num_variables() const override { return team_feature_count(n_); }
  /// Learner `agent`'s continuous state (team_features of learners()[agent]).
  void features(int agent, std::span<double> out) const override;
  /// The possession flag of robot `robot` in the current state.
  PossessionFlag flag(int robot) const;
  /// Robot `robot`'s role slot in the state numbering: 0 attacker, then supporter, defender
  /// last (only the roles the team size has).
  int role_slot(int robot) const;
  /// Robots that learn: home robots, and away robots in head-to-head.
  const std::vector<int>& learners() const { return learners_; }
  /// Starts an episode: kick-off positions jittered by up to 10 cm from `rng`.
  void reset(learning::Rng& rng);
  /// The state of learner robot `robot`.
  std::uint32_t state(int robot) const;
  /// Runs one epoch with one action per learner (in learners() order); fills rewards per
  /// learner. Returns true when the episode ended (max_decisions or a fault).
  bool step(const std::vector<std::uint32_t>& actions, std::vector<double>& rewards);
  /// The match.
  const sim::Match& match() const { return match_; }
  /// This episode's counters.
  const ConfrontationEpisode& episode() const { return episode_; }
  /// Possession ratio of `team`: its possession time / both teams' (0 if none).
  double possession_ratio(int team) const;
  /// Steal ratio of `team`: steals by it / possessions of the other team (0 if none).
  double steal_ratio(int team) const;
  /// Current role of robot `robot`.
  Role role(int robot) const { return roles_[static_cast<std::size_t>(robot)]; }
  /// Physics steps per epoch.
  int epoch_steps() const { return epoch_steps_; }
  /// Records a snapshot every `every` physics steps from the next reset (0: none).
  void set_record_every(int every) { record_every_ = every; }
  /// Drives the home team by the scripted team's behaviour (chasers pushing the ball toward the
  /// away goal with wheel speeds scaled by opponent_skill, the last home robot a keeper), the
  /// home learners' actions being ignored: the scripted baseline of the evaluation.
  void set_home_scripted(bool on) { home_scripted_ = on; }
  /// Recorded robot poses (flattened, robot-major per instant) every record_every steps.
  const std::vector<sim::MatchState>& recorded() const { return recorded_; }

 private:
  void update_roles();
  bool has_dribbler(int robot) const;
  WithBallAction with_ball_action(int robot, std::uint32_t action, const sim::MatchState& s) const;
  sim::Vec2 target_goal(int team) const;

  ConfrontationDef def_;
  sim::Match match_;
  AreaGrid grid_;
  std::uint32_t states_ = 0;
  int n_ = 2;
  int epoch_steps_ = 1;
  int record_every_ = 0;
  std::vector<int> learners_;
  std::vector<Role> roles_;
  std::unique_ptr<Driver> chase_;          ///< the scripted players' (pushing) chase
  std::unique_ptr<Driver> learner_chase_;  ///< a learner's move into the ball's area
  std::vector<sim::WheelCommand> learner_cmd_;
  std::optional<Goalkeeper> keeper_;
  std::optional<Goalkeeper> home_keeper_;  ///< the scripted home team's keeper
  /// With def.guard: one keeper controller per learner robot (fed every step, used when guarding).
  std::vector<std::optional<Goalkeeper>> guards_;
  bool home_scripted_ = false;
  ConfrontationEpisode episode_;
  std::vector<sim::MatchState> recorded_;
  std::vector<std::uint32_t> action_buffer_;
  std::vector<double> reward_buffer_;
};

/// Figures of one evaluation episode.
struct TeamEvaluation {
  double possession_ratio_home = 0, possession_ratio_away = 0;
  double steal_ratio_home = 0, steal_ratio_away = 0;
  int goals_home = 0, goals_away = 0;
  double with_ball_share = 0;  ///< of the home learners' decisions
};

/// Who plays the home team in an evaluation episode.
enum class TeamPolicy : std::uint8_t {
  kGreedy,    ///< the learners, greedy on their tables (ties broken at random)
  kRandom,    ///< the learners, a uniformly random action at every decision (= an untrained
              ///< team whose table holds one value everywhere, ties broken at random)
  kScripted,  ///< the scripted team's behaviour on the home side (set_home_scripted)
  kChase,     ///< the learners, always action 0: go for the ball, then its with-ball action 0
};

/// Chooses learner k's action (k indexes learners()) in the env's current state.
using TeamChooser = std::function<std::uint32_t(std::size_t k, learning::Rng& rng)>;

/// The greedy chooser of tabular learners: learner k's greedy action on tables[k] (ties broken
/// at random); tables must hold one table per learner (std::invalid_argument otherwise).
TeamChooser table_chooser(const ConfrontationEnv& env,
                          const std::vector<const learning::AnyQTable*>& tables);

/// evaluate_team with the greedy policy given by `greedy` (used for kGreedy and for away
/// learners) instead of tables.
TeamEvaluation evaluate_team(ConfrontationEnv& env, TeamPolicy policy, const TeamChooser& greedy,
                             learning::Rng& rng);

/// Runs one episode of `env` (reset from `rng`, so the same rng seed gives the same kick-off for
/// every policy) with the home team played by `policy`, without learning. Away learners (head
/// to head) act greedily on their tables; tables[k] is learners()[k]'s (home entries are unused
/// for kRandom and kScripted).
TeamEvaluation evaluate_team(ConfrontationEnv& env, TeamPolicy policy,
                             const std::vector<const learning::AnyQTable*>& tables,
                             learning::Rng& rng);
/// evaluate_team with TeamPolicy::kGreedy.
TeamEvaluation evaluate_team_greedy(ConfrontationEnv& env,
                                    const std::vector<const learning::AnyQTable*>& tables,
                                    learning::Rng& rng);

}  // namespace pitch::agents

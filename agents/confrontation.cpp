#include "agents/confrontation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "learning/policy.h"

#include "agents/grid_action.h"
#include "sim/field.h"

namespace pitch::agents {
namespace {

// A ball faster than this (m/s) rolling toward a robot with a dribbler is met as a pass.
constexpr double kPassSpeed = 0.2;

sim::WorldDef prepared(sim::WorldDef w, const ConfrontationDef& d) {
  for (int t = 0; t < 2; ++t) {
    auto& robots = w.teams[t].robots;
    if (robots.empty()) robots.emplace_back();
    const sim::RobotDef base = robots[0];
    robots.resize(static_cast<std::size_t>(d.team_size), base);
    const double sign = t == 0 ? -1.0 : 1.0;
    for (int i = 0; i < d.team_size; ++i) {
      const double y = (i - (d.team_size - 1) / 2.0) * 0.5;
      robots[static_cast<std::size_t>(i)].start = {sign * (0.4 + 0.4 * i), y,
                                                   t == 0 ? 0.0 : 3.14159265};
    }
  }
  w.referee.reset_on_goal = true;
  return w;
}

}  // namespace

void validate(const ConfrontationDef& d) {
  if (d.team_size < 1 || d.team_size > sim::kMaxRobotsPerTeam)
    throw std::invalid_argument("confrontation: team_size must be 1..5");
  if (!(d.epoch_time > 0) || !(d.role_hysteresis >= 0) || d.max_decisions < 1 ||
      !(d.opponent_skill > 0 && d.opponent_skill <= 1))
    throw std::invalid_argument(
        "confrontation: epoch_time > 0, role_hysteresis >= 0, max_decisions >= 1, "
        "opponent_skill in (0, 1]");
  validate(d.keeper);
  validate(d.actions);
  validate(d.tiles);
}

int confrontation_roles(int team_size) {
  return std::clamp(team_size, 1, 3);
}

std::uint32_t confrontation_states(const AreaGrid& grid, int team_size) {
  const auto a = static_cast<std::uint32_t>(grid.num_areas());
  return a * a * 4u * static_cast<std::uint32_t>(confrontation_roles(team_size));
}

std::uint32_t confrontation_state(const AreaGrid& grid, int team_size, int own_area, int ball_area,
                                  PossessionFlag flag, Role role) {
  const auto a = static_cast<std::uint32_t>(grid.num_areas());
  const int roles = confrontation_roles(team_size);
  // Roles a team of this size has, numbered 0..roles-1: attacker first, defender last.
  int slot = 0;
  if (roles == 3)
    slot = static_cast<int>(role);
  else if (role == Role::kDefender && roles == 2)
    slot = 1;
  else if (role != Role::kAttacker)
    throw std::invalid_argument("confrontation_state: a role this team size cannot have");
  return ((static_cast<std::uint32_t>(own_area) * a + static_cast<std::uint32_t>(ball_area)) * 4u +
          static_cast<std::uint32_t>(flag)) *
             static_cast<std::uint32_t>(roles) +
         static_cast<std::uint32_t>(slot);
}

std::vector<Role> assign_roles(const sim::MatchState& s, const std::vector<int>& robots,
                               const std::vector<Role>& previous, double hysteresis) {
  const std::size_t n = robots.size();
  std::vector<double> d(n);
  for (std::size_t i = 0; i < n; ++i)
    d[i] = (s.robots[static_cast<std::size_t>(robots[i])].pose.position() - s.ball.position).norm();
  std::size_t attacker = static_cast<std::size_t>(std::min_element(d.begin(), d.end()) - d.begin());
  for (std::size_t i = 0; i < n && i < previous.size(); ++i)
    if (previous[i] == Role::kAttacker && d[i] <= d[attacker] + hysteresis) attacker = i;
  std::vector<Role> roles(n, Role::kSupporter);
  roles[attacker] = Role::kAttacker;
  if (n > 1) {
    std::size_t defender = attacker == 0 ? 1 : 0;
    for (std::size_t i = 0; i < n; ++i)
      if (i != attacker && d[i] > d[defender]) defender = i;
    roles[defender] = Role::kDefender;
  }
  return roles;
}

ConfrontationEnv::ConfrontationEnv(const sim::WorldDef& world, const ConfrontationDef& def,
                                   int record_every)
    : def_((validate(def), def)),
      match_(prepared(world, def)),
      grid_(make_area_grid(world.field, def.grid)),
      states_(confrontation_states(grid_, def.team_size)),
      n_(def.team_size),
      record_every_(record_every) {
  epoch_steps_ = std::max(1, static_cast<int>(std::lround(def.epoch_time / world.physics.dt)));
  for (int i = 0; i < n_; ++i) learners_.push_back(i);
  if (def.opponent_learns)
    for (int i = 0; i < n_; ++i) learners_.push_back(n_ + i);
  roles_.assign(2 * static_cast<std::size_t>(n_), Role::kAttacker);
  chase_ = make_chase_driver(match_.def(), ChaseStyle::kPush);
  learner_chase_ = make_chase_driver(match_.def(), def.chase);
  if (!def.opponent_learns && n_ > 1) keeper_.emplace(match_.def(), 2 * n_ - 1, 1, def.keeper);
  if (n_ > 1) home_keeper_.emplace(match_.def(), n_ - 1, 0, def.keeper);
  guards_.resize(2 * static_cast<std::size_t>(n_));
  if (def.guard)
    for (int r : learners_)
      guards_[static_cast<std::size_t>(r)].emplace(match_.def(), r, r < n_ ? 0 : 1, def.keeper);
}

bool ConfrontationEnv::has_dribbler(int robot) const {
  return match_.robot_def(robot).dribbler.enabled;
}

// The with-ball actions of a robot with a dribbler: 0 shoot at the post away from the ball's
// side, 1 pass to the teammate nearest the attacked goal (a shot at the other post without
// one), 2 dribble toward the goal, 3 dribble away from the nearest opponent, 4 turn the ball
// away from the nearest opponent and hold it.
WithBallAction ConfrontationEnv::with_ball_action(int r, std::uint32_t a,
                                                  const sim::MatchState& s) const {
  const int team = r < n_ ? 0 : 1;
  const sim::Vec2 goal = target_goal(team);
  const sim::Vec2 me = s.robots[static_cast<std::size_t>(r)].pose.position();
  const double fwd = team == 0 ? 1.0 : -1.0;
  const double post = match_.def().field.goal.width / 2 - 0.06;
  const double side = s.ball.position.y >= 0 ? -1.0 : 1.0;
  int mate = -1, opponent = -1;
  for (int i = 0; i < 2 * n_; ++i) {
    if (i == r) continue;
    const sim::Vec2 p = s.robots[static_cast<std::size_t>(i)].pose.position();
    const bool same = (i < n_) == (r < n_);
    if (same &&
        (mate < 0 || (p - goal).norm() <
                         (s.robots[static_cast<std::size_t>(mate)].pose.position() - goal).norm()))
      mate = i;
    if (!same && (opponent < 0 ||
                  (p - me).norm() <
                      (s.robots[static_cast<std::size_t>(opponent)].pose.position() - me).norm()))
      opponent = i;
  }
  sim::Vec2 away{fwd, 0.0};
  if (opponent >= 0) {
    const sim::Vec2 d = me - s.robots[static_cast<std::size_t>(opponent)].pose.position();
    if (d.norm() > 1e-9) away = (1.0 / d.norm()) * d;
  }
  const WithBallDef& w = def_.with_ball;
  const sim::WorldDef& world = match_.def();
  switch (a) {
    case 0:
      return {world, r, WithBallKind::kShoot, {goal.x + fwd * 0.05, side * post}, w, s};
    case 1:
      if (mate >= 0)
        return {
            world, r, WithBallKind::kPass, s.robots[static_cast<std::size_t>(mate)].pose.position(),
            w,     s};
      return {world, r, WithBallKind::kShoot, {goal.x + fwd * 0.05, -side * post}, w, s};
    case 2:
      return {world, r, WithBallKind::kDribble, goal, w, s};
    case 3:
      return {world, r, WithBallKind::kDribble, me + w.dribble_distance * away, w, s};
    default:
      return {world, r, WithBallKind::kTurn, me + away, w, s};
  }
}

sim::Vec2 ConfrontationEnv::target_goal(int team) const {
  return sim::attacked_goal(match_.def().field, team);
}

void ConfrontationEnv::update_roles() {
  for (int t = 0; t < 2; ++t) {
    std::vector<int> robots;
    std::vector<Role> prev;
    for (int i = 0; i < n_; ++i) {
      robots.push_back(t * n_ + i);
      prev.push_back(roles_[static_cast<std::size_t>(t) * n_ + i]);
    }
    const auto roles = assign_roles(match_.state(), robots, prev, def_.role_hysteresis);
    for (int i = 0; i < n_; ++i) {
      auto& r = roles_[static_cast<std::size_t>(t) * n_ + i];
      if (episode_.decisions > 0 && r != roles[static_cast<std::size_t>(i)])
        ++episode_.role_switches[t];
      r = roles[static_cast<std::size_t>(i)];
    }
  }
}

void ConfrontationEnv::reset(learning::Rng& rng) {
  match_.reset();
  if (chase_) chase_->reset();
  if (keeper_) keeper_->reset();
  if (home_keeper_) home_keeper_->reset();
  for (auto& g : guards_)
    if (g) g->reset();
  episode_ = {};
  recorded_.clear();
  for (int r = 0; r < 2 * n_; ++r) {
    sim::Pose p = match_.state().robots[static_cast<std::size_t>(r)].pose;
    p.x += rng.uniform(-0.1, 0.1);
    p.y += rng.uniform(-0.1, 0.1);
    match_.set_robot_pose(r, p);
  }
  match_.set_ball({rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)});
  roles_.assign(2 * static_cast<std::size_t>(n_), Role::kSupporter);
  update_roles();
  if (record_every_ > 0) recorded_.push_back(match_.state());
}

PossessionFlag ConfrontationEnv::flag(int robot) const {
  const sim::MatchState& s = match_.state();
  const int team = robot < n_ ? 0 : 1;
  if (s.possession.robot == robot) return PossessionFlag::kMe;
  if (s.possession.team == team) return PossessionFlag::kTeammate;
  if (s.possession.team >= 0) return PossessionFlag::kOpponent;
  return PossessionFlag::kFree;
}

int ConfrontationEnv::role_slot(int robot) const {
  const Role role = roles_[static_cast<std::size_t>(robot)];
  if (confrontation_roles(n_) == 3) return static_cast<int>(role);
  return role == Role::kDefender ? 1 : 0;
}

std::uint32_t ConfrontationEnv::state(int robot) const {
  const sim::MatchState& s = match_.state();
  const int team = robot < n_ ? 0 : 1;
  // Away learners see a mirrored field so both teams learn "toward +x".
  sim::Vec2 me = s.robots[static_cast<std::size_t>(robot)].pose.position(), ball = s.ball.position;
  if (team == 1) {
    me = {-me.x, -me.y};
    ball = {-ball.x, -ball.y};
  }
  return confrontation_state(grid_, n_, area_of(grid_, me), area_of(grid_, ball), flag(robot),
                             roles_[static_cast<std::size_t>(robot)]);
}

void ConfrontationEnv::features(int agent, std::span<double> out) const {
  const int r = learners_[static_cast<std::size_t>(agent)];
  team_features(match_.state(), match_.def().field, n_, r, static_cast<int>(flag(r)), role_slot(r),
                out);
}

bool ConfrontationEnv::step(const std::vector<std::uint32_t>& actions,
                            std::vector<double>& rewards) {
  if (actions.size() != learners_.size())
    throw std::invalid_argument("ConfrontationEnv::step: one action per learner");
  const sim::MatchState s0 = match_.state();
  const int robots = 2 * n_;
  // One controller per learner: a possession action when it holds the ball, else a grid move.
  std::vector<std::optional<BallAction>> shots(static_cast<std::size_t>(robots));
  std::vector<std::optional<GridMove>> moves(static_cast<std::size_t>(robots));
  std::vector<bool> chasing(static_cast<std::size_t>(robots), false);
  std::vector<bool> guarding(static_cast<std::size_t>(robots), false);
  std::vector<std::optional<WithBallAction>> dribbles(static_cast<std::size_t>(robots));
  for (std::size_t k = 0; k < learners_.size(); ++k) {
    const int r = learners_[k];
    const int team = r < n_ ? 0 : 1;
    const auto a = actions[k];
    ++episode_.learner_decisions[static_cast<std::size_t>(team)];
    if (s0.possession.robot == r) ++episode_.with_ball_decisions[static_cast<std::size_t>(team)];
    if (team == 0 && home_scripted_) continue;  // driven by the scripted behaviour below
    if (s0.possession.robot == r && has_dribbler(r)) {
      dribbles[static_cast<std::size_t>(r)].emplace(with_ball_action(r, a, s0));
    } else if (s0.possession.robot == r) {
      const sim::Vec2 goal = target_goal(team);
      const sim::Vec2 b = s0.ball.position;
      const double side = (a == 1 ? -1.0 : 1.0) * (b.y >= 0 ? -1.0 : 1.0);
      const double w = match_.def().field.goal.width / 2 - 0.06;
      const double fwd = team == 0 ? 1.0 : -1.0;
      switch (a) {
        case 0:
        case 1:
          shots[static_cast<std::size_t>(r)].emplace(match_.def(), r, BallActionKind::kShot,
                                                     sim::Vec2{goal.x + fwd * 0.05, side * w},
                                                     def_.actions, s0);
          break;
        case 2:
          shots[static_cast<std::size_t>(r)].emplace(match_.def(), r, BallActionKind::kDribble,
                                                     goal, def_.actions, s0);
          break;
        default:
          shots[static_cast<std::size_t>(r)].emplace(
              match_.def(), r, BallActionKind::kDribble,
              b + sim::Vec2{0.0, (a == 3 ? 1.0 : -1.0) * fwd}, def_.actions, s0);
      }
    } else if (def_.guard && a == static_cast<std::uint32_t>(GridAction::kLeft)) {
      // The move toward the own goal (left on the learner's, possibly mirrored, grid) guards it.
      guarding[static_cast<std::size_t>(r)] = true;
    } else {
      // Away learners act on the mirrored grid: up/down and left/right swap.
      GridAction g = static_cast<GridAction>(a);
      if (team == 1) {
        if (g == GridAction::kUp)
          g = GridAction::kDown;
        else if (g == GridAction::kDown)
          g = GridAction::kUp;
        else if (g == GridAction::kLeft)
          g = GridAction::kRight;
        else if (g == GridAction::kRight)
          g = GridAction::kLeft;
      }
      // A move into the ball's area goes for the ball itself (gets behind it and pushes it
      // toward the attacked goal); other moves drive to the neighbouring area's centre.
      // With chase: collect, stay is "go for the ball" wherever it is.
      const int from = area_of(grid_, s0.robots[static_cast<std::size_t>(r)].pose.position());
      // With a dribbler, "go for the ball" meets a ball rolling toward the robot (a pass) by
      // facing it and trapping it.
      const sim::Vec2 to_me =
          s0.robots[static_cast<std::size_t>(r)].pose.position() - s0.ball.position;
      if (has_dribbler(r) && g == GridAction::kStay && def_.chase == ChaseStyle::kCollect &&
          s0.ball.velocity.norm() > kPassSpeed &&
          s0.ball.velocity.dot(to_me) > 0.8 * s0.ball.velocity.norm() * to_me.norm()) {
        dribbles[static_cast<std::size_t>(r)].emplace(match_.def(), r, WithBallKind::kReceive,
                                                      sim::Vec2{}, def_.with_ball, s0);
        continue;
      }
      if ((def_.chase == ChaseStyle::kCollect && g == GridAction::kStay) ||
          neighbour_area(grid_, from, g) == area_of(grid_, s0.ball.position))
        chasing[static_cast<std::size_t>(r)] = true;
      else
        moves[static_cast<std::size_t>(r)].emplace(match_.def(), grid_, def_.epoch, r, g, s0);
    }
  }

  std::vector<sim::WheelCommand> cmd(static_cast<std::size_t>(robots));
  learner_cmd_.resize(static_cast<std::size_t>(robots));
  std::array<int, 2> steals{}, goals{};
  for (int k = 0; k < epoch_steps_; ++k) {
    const sim::MatchState& s = match_.state();
    chase_->commands(s, cmd);
    learner_chase_->commands(s, learner_cmd_);
    if (!def_.opponent_learns) {
      for (int r = n_; r < robots; ++r) {
        auto& c = cmd[static_cast<std::size_t>(r)];
        c.left *= def_.opponent_skill;
        c.right *= def_.opponent_skill;
      }
      if (keeper_) cmd[static_cast<std::size_t>(keeper_->robot())] = keeper_->command(s);
    }
    if (home_scripted_) {
      for (int r = 0; r < n_; ++r) {
        auto& c = cmd[static_cast<std::size_t>(r)];
        c.left *= def_.opponent_skill;
        c.right *= def_.opponent_skill;
      }
      if (home_keeper_)
        cmd[static_cast<std::size_t>(home_keeper_->robot())] = home_keeper_->command(s);
    }
    for (int r : learners_) {
      if (home_scripted_ && r < n_) continue;
      auto& c = cmd[static_cast<std::size_t>(r)];
      auto& shot = shots[static_cast<std::size_t>(r)];
      auto& move = moves[static_cast<std::size_t>(r)];
      auto& dribble = dribbles[static_cast<std::size_t>(r)];
      auto& guard = guards_[static_cast<std::size_t>(r)];
      // A guard's keeper controller sees every step (its reaction delay reads the history).
      const sim::WheelCommand keep = guard ? guard->command(s) : sim::WheelCommand{};
      if (dribble)
        c = dribble->command(s);  // done: stopped, dribbler spinning (hold)
      else if (shot && !shot->done())
        c = shot->command(s);
      else if (chasing[static_cast<std::size_t>(r)])
        c = learner_cmd_[static_cast<std::size_t>(r)];
      else if (guarding[static_cast<std::size_t>(r)])
        c = keep;
      else if (move && !move->done())
        c = move->command(s);
      else
        c = {};
      if (has_dribbler(r)) c.dribble = true;
    }
    const sim::MatchState& n = match_.step(cmd);
    ++episode_.physics_steps;
    if (record_every_ > 0 && n.tick % record_every_ == 0) recorded_.push_back(n);
    if (n.events.steal_team >= 0) ++steals[static_cast<std::size_t>(n.events.steal_team)];
    if (n.events.goal_team >= 0) ++goals[static_cast<std::size_t>(n.events.goal_team)];
    if (n.fault != sim::Fault::kNone) break;
  }
  ++episode_.decisions;
  const sim::MatchState& s = match_.state();
  update_roles();

  const ConfrontationRewards& w = def_.rewards;
  if (episode_.reward_terms.empty())
    episode_.reward_terms = {
        {"reward_goal", 0}, {"reward_conceded", 0},          {"reward_steal", 0},
        {"reward_lost", 0}, {"reward_attacker_progress", 0}, {"reward_defender_goal_side", 0},
        {"reward_step", 0}, {"reward_possession", 0}};
  rewards.assign(learners_.size(), 0.0);
  for (std::size_t k = 0; k < learners_.size(); ++k) {
    const int r = learners_[k];
    const int team = r < n_ ? 0 : 1, other = 1 - team;
    const sim::Vec2 goal = target_goal(team), own = target_goal(other);
    const double progress = (s0.ball.position - goal).norm() - (s.ball.position - goal).norm();
    const Role role = roles_[static_cast<std::size_t>(r)];
    const sim::Vec2 me = s.robots[static_cast<std::size_t>(r)].pose.position();
    const bool goal_side = (me - own).norm() < (s.ball.position - own).norm();
    const double terms[] = {
        w.goal * goals[team],
        w.conceded * goals[other],
        w.steal * steals[team],
        w.lost * steals[other],
        role == Role::kAttacker && s.events.goal_team < 0 && goals[0] + goals[1] == 0
            ? w.attacker_progress * progress
            : 0.0,
        role == Role::kDefender && goal_side ? w.defender_goal_side : 0.0,
        w.step,
        s.possession.team == team ? w.possession : 0.0};
    double sum = 0;
    for (std::size_t t = 0; t < std::size(terms); ++t) {
      sum += terms[t];
      if (team == 0) episode_.reward_terms[t].second += terms[t];
    }
    rewards[k] = sum;
    episode_.reward[static_cast<std::size_t>(team)] += sum;
  }
  episode_.goals[0] += goals[0];
  episode_.goals[1] += goals[1];
  episode_.done = s.fault != sim::Fault::kNone ||
                  episode_.decisions >= static_cast<std::uint64_t>(def_.max_decisions);
  return episode_.done;
}

double ConfrontationEnv::possession_ratio(int team) const {
  const auto& t = match_.record().possession_time;
  const double both = t[0] + t[1];
  return both > 0 ? t[static_cast<std::size_t>(team)] / both : 0.0;
}

double ConfrontationEnv::steal_ratio(int team) const {
  const auto& r = match_.record();
  const int opp = r.possessions[static_cast<std::size_t>(1 - team)];
  return opp > 0 ? static_cast<double>(r.steals[static_cast<std::size_t>(team)]) / opp : 0.0;
}

void ConfrontationEnv::reset(learning::Rng& rng, std::span<std::uint32_t> states) {
  reset(rng);
  for (std::size_t k = 0; k < learners_.size(); ++k) states[k] = state(learners_[k]);
}

void ConfrontationEnv::step(std::span<const std::uint32_t> actions, learning::Rng&,
                            std::span<learning::Step> steps) {
  action_buffer_.assign(actions.begin(), actions.end());
  const bool done = step(action_buffer_, reward_buffer_);
  for (std::size_t k = 0; k < learners_.size(); ++k) {
    learning::Step& st = steps[k];
    st.next_state = state(learners_[k]);
    st.reward = reward_buffer_[k];
    st.terminal = false;
    st.truncated = done;
    st.success = false;
  }
}

std::vector<std::string> ConfrontationEnv::metric_names() const {
  return {"possession_ratio_home",
          "possession_ratio_away",
          "steal_ratio_home",
          "steal_ratio_away",
          "goals_home",
          "goals_away",
          "role_switches_home",
          "return_home",
          "physics_steps",
          "with_ball_decisions",
          "with_ball_share",
          "reward_goal",
          "reward_conceded",
          "reward_steal",
          "reward_lost",
          "reward_attacker_progress",
          "reward_defender_goal_side",
          "reward_step",
          "reward_possession"};
}

void ConfrontationEnv::episode_metrics(learning::Metrics& out) const {
  out.emplace_back("possession_ratio_home", possession_ratio(0));
  out.emplace_back("possession_ratio_away", possession_ratio(1));
  out.emplace_back("steal_ratio_home", steal_ratio(0));
  out.emplace_back("steal_ratio_away", steal_ratio(1));
  out.emplace_back("goals_home", episode_.goals[0]);
  out.emplace_back("goals_away", episode_.goals[1]);
  out.emplace_back("role_switches_home", episode_.role_switches[0]);
  out.emplace_back("return_home", episode_.reward[0]);
  out.emplace_back("physics_steps", static_cast<double>(episode_.physics_steps));
  const auto with_ball = episode_.with_ball_decisions[0];
  const auto decisions = episode_.learner_decisions[0];
  out.emplace_back("with_ball_decisions", static_cast<double>(with_ball));
  out.emplace_back("with_ball_share",
                   decisions > 0 ? static_cast<double>(with_ball) / decisions : 0.0);
  const std::vector<std::string> names = metric_names();
  for (std::size_t i = 11; i < names.size(); ++i) {
    double v = 0.0;
    for (const auto& [name, value] : episode_.reward_terms)
      if (name == names[i]) v = value;
    out.emplace_back(names[i], v);
  }
}

TeamEvaluation evaluate_team_greedy(ConfrontationEnv& env,
                                    const std::vector<const learning::AnyQTable*>& tables,
                                    learning::Rng& rng) {
  return evaluate_team(env, TeamPolicy::kGreedy, tables, rng);
}

TeamChooser table_chooser(const ConfrontationEnv& env,
                          const std::vector<const learning::AnyQTable*>& tables) {
  if (tables.size() != env.learners().size())
    throw std::invalid_argument("evaluate_team: one table per learner");
  return [&env, tables](std::size_t k, learning::Rng& r) {
    const std::uint32_t s = env.state(env.learners()[k]);
    return std::visit(
        [&](const auto& q) { return learning::argmax_random_tie(q.row(s), env.num_actions(), r); },
        *tables[k]);
  };
}

TeamEvaluation evaluate_team(ConfrontationEnv& env, TeamPolicy policy,
                             const std::vector<const learning::AnyQTable*>& tables,
                             learning::Rng& rng) {
  return evaluate_team(env, policy, table_chooser(env, tables), rng);
}

TeamEvaluation evaluate_team(ConfrontationEnv& env, TeamPolicy policy, const TeamChooser& greedy,
                             learning::Rng& rng) {
  const std::size_t n = env.learners().size();
  env.reset(rng);
  env.set_home_scripted(policy == TeamPolicy::kScripted);
  std::vector<std::uint32_t> a(n);
  std::vector<double> rewards;
  bool done = false;
  while (!done) {
    for (std::size_t k = 0; k < n; ++k) {
      const bool home = env.team(static_cast<int>(k)) == 0;
      if (home && (policy == TeamPolicy::kScripted || policy == TeamPolicy::kChase))
        a[k] = 0;
      else if (home && policy == TeamPolicy::kRandom)
        a[k] = rng.below(env.num_actions());
      else
        a[k] = greedy(k, rng);
    }
    done = env.step(a, rewards);
  }
  env.set_home_scripted(false);
  TeamEvaluation out;
  out.possession_ratio_home = env.possession_ratio(0);
  out.possession_ratio_away = env.possession_ratio(1);
  out.steal_ratio_home = env.steal_ratio(0);
  out.steal_ratio_away = env.steal_ratio(1);
  out.goals_home = env.episode().goals[0];
  out.goals_away = env.episode().goals[1];
  const auto& e = env.episode();
  out.with_ball_share = e.learner_decisions[0] > 0
                            ? static_cast<double>(e.with_ball_decisions[0]) / e.learner_decisions[0]
                            : 0.0;
  return out;
}

}  // namespace pitch::agents

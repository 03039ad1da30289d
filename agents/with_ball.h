// pitch::agents with-ball actions on the dribbler (issue 24): per-step controllers for a robot
// whose dribbler holds the ball. Turn with the ball to face a point, pass (turn, then kick with
// the power that makes the ball arrive at a set speed), shoot (turn, full-power kick), dribble
// toward a point, hold, and receive (face the ball, trap it on the dribbler). Every turn and
// speed change stays inside the dribbler's limits (hold_limits), so the ball stays on the face
// until the kick; nothing is teleported.
#pragma once

#include "sim/command.h"
#include "sim/match_state.h"
#include "sim/world_def.h"

namespace pitch::agents {

/// The motion a with-ball controller allows itself so that the dribbler keeps the ball: a share
/// of the dribbler's limits (sim::DribblerDef) for this robot and ball.
struct HoldLimits {
  double turn_rate = 0.0;   ///< rad/s
  double turn_accel = 0.0;  ///< rad/s^2
  double accel = 0.0;       ///< m/s^2, forward speed change
};

/// share x the dribbler's limits: turn rate sqrt(F / (m d)), turn acceleration F / (m d),
/// acceleration F / m (F = hold_force, m = ball mass, d = robot centre to held ball centre).
HoldLimits hold_limits(const sim::RobotDef& robot, const sim::BallDef& ball, double share);

/// The kick power (share of robot.kicker.impulse, at most 1) that sends a resting ball
/// `distance` metres so that it arrives at `arrival_speed` under the ball's rolling
/// deceleration and damping.
double pass_power(const sim::RobotDef& robot, const sim::BallDef& ball, double distance,
                  double arrival_speed);

/// Tuning of the with-ball actions.
struct WithBallDef {
  double limit_share = 0.85;         ///< share of the dribbler's limits used (hold_limits)
  double align_angle = 0.035;        ///< heading error accepted before a kick, rad (2 degrees)
  double pass_arrival_speed = 0.35;  ///< a pass reaches the teammate at this speed, m/s
  double dribble_speed = 0.4;        ///< top speed of a dribble, m/s
  double dribble_distance = 0.3;     ///< longest dribble, m
  double timeout = 2.0;              ///< longest action, s

  friend bool operator==(const WithBallDef&, const WithBallDef&) = default;
};

/// Throws std::invalid_argument for a share outside (0, 1] or a non-positive figure.
void validate(const WithBallDef& def);

/// What a with-ball action does.
enum class WithBallKind {
  kTurn,     ///< turn in place, ball held, to face the target
  kPass,     ///< turn to face the target (a teammate), kick at pass_power to reach it
  kShoot,    ///< turn to face the target (a point inside a post), full-power kick
  kDribble,  ///< turn toward the target, drive the ball toward it (at most dribble_distance)
  kHold,     ///< stand, ball held
  kReceive,  ///< face the ball and trap it on the dribbler (the target is unused)
};

/// One with-ball action of one robot, stepped once per physics step.
class WithBallAction {
 public:
  /// The action of robot `robot` (index into MatchState::robots) toward `target`.
  WithBallAction(const sim::WorldDef& world, int robot, WithBallKind kind, sim::Vec2 target,
                 const WithBallDef& def, const sim::MatchState& state);
  /// The command for the next step, from the latest snapshot (the dribbler always spins).
  sim::WheelCommand command(const sim::MatchState& state);
  /// True once the action has finished: aligned (turn), kicked (pass, shoot), arrived
  /// (dribble), trapped (receive), the ball lost, or the timeout. Hold runs to its timeout.
  bool done() const { return done_; }
  /// True once the kick was commanded (pass, shoot).
  bool kicked() const { return kicked_; }
  /// Steps the action has run.
  int ticks() const { return ticks_; }

 private:
  sim::WheelCommand wheels(double v, double w, bool kick = false, double power = 1.0) const;
  double turn_rate_toward(double heading_error);
  sim::WheelCommand receive(const sim::MatchState& s);

  sim::RobotDef robot_def_;
  sim::BallDef ball_def_;
  int robot_ = 0;
  WithBallKind kind_;
  WithBallDef def_;
  HoldLimits limits_;
  sim::Vec2 target_;
  sim::Vec2 start_;
  sim::Vec2 dir_;  ///< a dribble's direction, fixed when its turn ends
  sim::Vec2 end_;  ///< where a dribble stops
  bool dribbling_ = false;
  double dt_ = 0.0;
  double w_ = 0.0;  ///< commanded turn rate, ramped within limits_
  double v_ = 0.0;  ///< commanded forward speed, ramped within limits_
  bool turned_ = false;
  bool kicked_ = false;
  bool done_ = false;
  int ticks_ = 0;
  int max_ticks_ = 0;
  int loose_ticks_ = 0;  ///< consecutive steps without the grip
  int held_ticks_ = 0;   ///< consecutive steps with the grip (receive)
};

}  // namespace pitch::agents

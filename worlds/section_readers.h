// pitch::worlds section readers (internal to worlds/): each reads one part of a world file
// from a MapReader into its plain struct and checks it, naming key paths in errors.
#pragma once

#include "agents/ball_finding_def.h"
#include "agents/confrontation.h"
#include "agents/shoot_def.h"
#include "learning/gridworld.h"
#include "sim/world_def.h"
#include "worlds/map_reader.h"
#include "worlds/world.h"
#include "worlds/world_loader.h"

namespace pitch::worlds {

/// physics, field, ball, robot, teams, referee -> a validated sim::WorldDef.
void read_sim(MapReader& root, sim::WorldDef& def);

/// experiment (kind: gridworld) -> a validated GridworldSpec.
void read_gridworld(MapReader& experiment, learning::GridworldSpec& spec);

/// experiment (kind: ball_finding) -> a validated BallFindingDef (needs the field of `sim`).
void read_ball_finding(MapReader& experiment, const sim::WorldDef& sim,
                       agents::BallFindingDef& def);

/// experiment (kind: shoot) -> a validated ShootDef (needs the field of `sim`).
void read_shoot(MapReader& experiment, const sim::WorldDef& sim, agents::ShootDef& def);
/// experiment (kind: confrontation) -> a ConfrontationDef.
void read_confrontation(MapReader& experiment, agents::ConfrontationDef& def);
/// experiment (kind: keepaway) -> a KeepawayDef, keepers and takers the teams of `sim`
/// (checked in check_experiment).
void read_keepaway(MapReader& experiment, const sim::WorldDef& sim, agents::KeepawayDef& def);
/// epoch -> EpochDef (tolerance, timeout, stay); finishes the reader.
void read_epoch(MapReader& epoch, agents::EpochDef& def);
/// buckets and actions of an experiment -> possession buckets and ball actions.
void read_possession(MapReader& experiment, agents::PossessionBuckets& buckets,
                     agents::BallActionDef& actions);
/// keeper -> GoalkeeperDef; finishes the reader.
void read_keeper(MapReader& keeper, agents::GoalkeeperDef& def);

/// learning -> LearningDef.
void read_learning(MapReader& learning, LearningDef& def);

/// training -> TrainingDef.
void read_training(MapReader& training, TrainingDef& def);

/// Checks that need several sections, with marks from `tree` (experiment_checks.cpp): the dense
/// table against learning.max_table_mb, the ball-finding state index and start positions, the
/// environments' own validators. Throws ConfigError.
void check_experiment(const World& world, const Value& tree);

/// The merged tree of a world file and its `extends` chain, before overrides (world_loader.cpp;
/// the sweep loader reads it once for all its configurations).
Value load_world_tree(const std::string& path);
/// The world of a tree from load_world_tree with `overrides` applied, named `path`.
World read_world_tree(Value tree, const std::string& path, const std::vector<Override>& overrides);

}  // namespace pitch::worlds

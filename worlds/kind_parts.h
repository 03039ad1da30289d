// pitch::worlds kind parts (internal to worlds/): each kind's functions of the kind table
// (kind_table.h), defined in worlds/<kind>_kind.cpp.
#pragma once

#include <ostream>
#include <string>
#include <string_view>

#include "worlds/kind_table.h"

namespace pitch::worlds {

// gridworld_kind.cpp
void read_gridworld_kind(MapReader& experiment, World& w);
TableShape gridworld_table_shape(const World& w);
void check_gridworld_kind(const World& w, const Value& tree);
std::string gridworld_unused_key(const World& w, std::string_view path);
void describe_gridworld(const World& w, std::ostream& out);

// ball_finding_kind.cpp
void read_ball_finding_kind(MapReader& experiment, World& w);
TableShape ball_finding_table_shape(const World& w);
void check_ball_finding_kind(const World& w, const Value& tree);
std::string ball_finding_unused_key(const World& w, std::string_view path);
void describe_ball_finding(const World& w, std::ostream& out);

// shoot_kind.cpp
void read_shoot_kind(MapReader& experiment, World& w);
TableShape shoot_table_shape(const World& w);
void check_shoot_kind(const World& w, const Value& tree);
std::string shoot_unused_key(const World& w, std::string_view path);

// confrontation_kind.cpp
void read_confrontation_kind(MapReader& experiment, World& w);
TableShape confrontation_table_shape(const World& w);
void check_confrontation_kind(const World& w, const Value& tree);
std::string confrontation_unused_key(const World& w, std::string_view path);

// keepaway_kind.cpp
void read_keepaway_kind(MapReader& experiment, World& w);
void check_keepaway_kind(const World& w, const Value& tree);
std::string keepaway_unused_key(const World& w, std::string_view path);
void describe_keepaway(const World& w, std::ostream& out);

}  // namespace pitch::worlds

// pitch::worlds name rule: what a world's, a check's or a sweep's name may hold. A name becomes a
// directory name (runs/<world>-<algo>-<seed>, <out>/<check>, runs/sweep-<name>), a JSON string
// and text on the report's and the replays' pages, so it is held to what all of them carry
// plainly: 1 to 128 ASCII letters, digits, '.', '_', '-' or '+', not starting with a dot.
#pragma once

#include <string>
#include <string_view>

namespace pitch::worlds {

/// The longest name, in bytes.
inline constexpr std::size_t kMaxNameBytes = 128;

/// Why `name` cannot be a world, check or sweep name ("" when it can): the rule above.
std::string name_problem(std::string_view name);

/// `name` for a one-line message: printable ASCII as is, other bytes as \xNN, at most 64 bytes.
std::string shown_name(std::string_view name);

}  // namespace pitch::worlds

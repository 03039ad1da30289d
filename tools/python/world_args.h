// pitch Python module, worlds from Python arguments: `--set` overrides from keyword arguments
// (`learning__alpha=0.3`) and dicts (`{"learning.alpha": 0.3}`), world loading, and the
// translation of the run engine's errors into Python exceptions (pitch.ConfigError carries the
// CLI's located one-line message; bind_errors in bindings.h).
#pragma once

#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "worlds/world.h"
#include "worlds/world_loader.h"

namespace pitch::python {

/// "key.path=value" for every item of `overrides` (a dict, or None) and then of `kwargs`
/// (double underscores stand for dots); values as YAML: bool true/false, numbers by repr, str as
/// written, lists and tuples as flow sequences. TypeError for anything else.
std::vector<std::string> override_assignments(const pybind11::object& overrides,
                                              const pybind11::kwargs& kwargs);

/// Loads `path` with the assignments as `--set` overrides (errors read `--set:N:COL: ...` as in
/// the CLI). worlds::ConfigError on bad input.
worlds::World load_world_args(const std::string& path, const std::vector<std::string>& sets,
                              const std::vector<worlds::Override>& flags = {});

}  // namespace pitch::python

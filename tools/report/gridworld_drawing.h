// pitch::report gridworld drawing: the one picture of a gridworld (its cells, the cliff, the start
// and the goal) under every gridworld image: `pitch render`'s greedy path, `pitch check`'s and
// `pitch diff`'s path overlays.
#pragma once

#include "learning/gridworld.h"
#include "render/scene.h"
#include "render/scene_builders.h"

namespace pitch::report {

/// The gridworld `g` about `width` pixels wide (cells of 16 to 48 pixels): its grid, the cliff
/// cells (grey), the start (blue) and the goal (green).
render::Scene gridworld_scene(const learning::GridworldSpec& g, int width);

/// The cell layout gridworld_scene draws (cell (col, row)'s centre, in the scene's coordinates).
render::GridLayout gridworld_layout(const learning::GridworldSpec& g);

}  // namespace pitch::report

// pitch Python module, env.render(): the scenes of an environment's current state (the
// environment table, env_table.h, gives each kind's) drawn off-screen (OSMesa, pitch::render):
// the field, the area grid, every robot (home blue, away orange) and the ball for the physics
// kinds, team play and keepaway; the grid, cliff, goal and agent for the gridworlds.
#pragma once

#include "learning/gridworld.h"
#include "render/image.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "sim/match.h"

namespace pitch::python {

/// The size of render() frames of physics worlds, pixels (gridworlds: 48 px per cell).
inline constexpr int kRenderWidth = 800;
inline constexpr int kRenderHeight = 560;

/// A match's current state: the field with a grid_cols x grid_rows area grid (0: none), every
/// robot (home blue, away orange) and the ball, kRenderWidth x kRenderHeight.
render::Scene match_scene(const sim::Match& match, int grid_cols, int grid_rows);
/// A gridworld's current state: the grid, the cliff, the goal and the agent, 48 px per cell.
render::Scene gridworld_scene(const learning::Gridworld& g);
/// Copies an RGBA image's RGB channels into `rgb` (height x width x 3 bytes).
void copy_rgb(const render::Image& image, std::uint8_t* rgb);

}  // namespace pitch::python

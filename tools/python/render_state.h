// pitch Python module, env.render(): the current state of an environment drawn off-screen
// (OSMesa, pitch::render): the field, the area grid, every robot (home blue, away orange) and
// the ball for the physics kinds, team play and keepaway; the grid, cliff, goal and agent for the
// gridworlds.
#pragma once

#include "render/image.h"
#include "render/renderer.h"
#include "tools/python/env_core.h"
#include "tools/python/keepaway_core.h"
#include "tools/python/multi_env_core.h"

namespace pitch::python {

/// The size of render() frames of physics worlds, pixels (gridworlds: 48 px per cell).
inline constexpr int kRenderWidth = 800;
inline constexpr int kRenderHeight = 560;

/// Draws `core`'s current state with `renderer` into `out` (RGBA, top row first).
void render_state(const EnvCore& core, render::Renderer& renderer, render::Image& out);
/// Draws a team-play match's current state the same way.
void render_state(const MultiEnvCore& core, render::Renderer& renderer, render::Image& out);
/// Draws a keepaway match's current state the same way.
void render_state(const KeepawayCore& core, render::Renderer& renderer, render::Image& out);
/// Copies an RGBA image's RGB channels into `rgb` (height x width x 3 bytes).
void copy_rgb(const render::Image& image, std::uint8_t* rgb);

}  // namespace pitch::python

// pitch::render colours: colour-blind-friendly categorical palettes and a sequential colour map.
#pragma once

#include "render/scene.h"

namespace pitch::render {

/// The i-th series colour for light backgrounds (Okabe-Ito order: blue, vermillion, bluish
/// green, orange, reddish purple, sky blue, yellow, black); cycles for i >= 8.
Color palette(int i);

/// The i-th trajectory colour for the green field (Okabe-Ito, chosen to stand out on grass:
/// orange, sky blue, yellow, reddish purple, white, vermillion, blue, bluish green); cycles.
Color field_palette(int i);

/// Viridis colour map (perceptually uniform, colour-blind-friendly); t in [0, 1], clamped.
Color viridis(double t);

/// Linear interpolation between two colours, t in [0, 1].
Color mix(Color a, Color b, double t);

}  // namespace pitch::render

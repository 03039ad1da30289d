// pitch::render: everything in one include, for tools.
#pragma once

#include "render/gl_context.h"
#include "render/image.h"
#include "render/palette.h"
#include "render/plot.h"
#include "render/png_io.h"
#include "render/rasterize_gl.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "render/scene_builders.h"
#include "render/text.h"
#include "render/ticks.h"

// pitch::render OSMesa loading (internal): the library is opened on first use.
#pragma once

namespace pitch::render::detail {

/// Loads libOSMesa and resolves the GL entry points the renderer uses; throws
/// std::runtime_error naming the library when it cannot. Safe to call from several threads.
void load_osmesa();

}  // namespace pitch::render::detail

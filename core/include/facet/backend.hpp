// Which graphics API a device runs on.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace facet {

enum class Backend : uint8_t { OpenGL, Vulkan };

const char* toString(Backend backend); // "opengl", "vulkan"
// Accepts "opengl"/"gl" and "vulkan"/"vk" (any case); anything else throws an Error listing the valid names.
Backend parseBackend(std::string_view name);
// The backends this build of Facet contains (a driver may still be missing at run time).
std::vector<Backend> compiledBackends();

} // namespace facet

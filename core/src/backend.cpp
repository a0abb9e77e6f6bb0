#include "facet/backend.hpp"

#include "facet/error.hpp"

#include <algorithm>
#include <cctype>
#include <string>

namespace facet {

const char* toString(Backend backend) {
    switch (backend) {
    case Backend::OpenGL:
        return "opengl";
    case Backend::Vulkan:
        return "vulkan";
    }
    return "unknown";
}

Backend parseBackend(std::string_view name) {
    std::string lower(name);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (lower == "opengl" || lower == "gl") return Backend::OpenGL;
    if (lower == "vulkan" || lower == "vk") return Backend::Vulkan;
    fail(ErrorCode::InvalidArgument,
         "unknown backend '" + std::string(name) + "': valid names are opengl (or gl) and vulkan (or vk)");
}

} // namespace facet

// The one place that knows every backend built into this Facet.
#include "facet/detail/backend_interface.hpp"
#include "facet/error.hpp"
#include "opengl/gl_device.hpp"
#include "vulkan/vk_device.hpp"

namespace facet {

std::vector<Backend> compiledBackends() {
    return {Backend::OpenGL, Backend::Vulkan};
}

namespace detail {

std::unique_ptr<DeviceBackend> createBackend(const DeviceDesc& desc) {
    switch (desc.backend) {
    case Backend::OpenGL:
        return std::make_unique<gl::GLDevice>(desc);
    case Backend::Vulkan:
        return std::make_unique<vk::VKDevice>(desc);
    }
    fail(ErrorCode::InvalidArgument,
         "unknown backend value " + std::to_string(static_cast<int>(desc.backend)));
}

} // namespace detail
} // namespace facet

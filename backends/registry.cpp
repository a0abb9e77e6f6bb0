// The one place that knows which backends this Facet contains (FACET_WITH_OPENGL, FACET_WITH_VULKAN).
#include "facet/detail/backend_interface.hpp"
#include "facet/error.hpp"
#if FACET_WITH_OPENGL
#include "opengl/gl_device.hpp"
#endif
#if FACET_WITH_VULKAN
#include "vulkan/vk_device.hpp"
#endif

namespace facet {

std::vector<Backend> compiledBackends() {
    std::vector<Backend> backends;
#if FACET_WITH_OPENGL
    backends.push_back(Backend::OpenGL);
#endif
#if FACET_WITH_VULKAN
    backends.push_back(Backend::Vulkan);
#endif
    return backends;
}

namespace {

std::unique_ptr<detail::DeviceBackend> createBackend(const DeviceDesc& desc) {
    switch (desc.backend) {
    case Backend::OpenGL:
#if FACET_WITH_OPENGL
        return std::make_unique<gl::GLDevice>(desc);
#else
        break;
#endif
    case Backend::Vulkan:
#if FACET_WITH_VULKAN
        return std::make_unique<vk::VKDevice>(desc);
#else
        break;
#endif
    default:
        fail(ErrorCode::InvalidArgument,
             "unknown backend value " + std::to_string(static_cast<int>(desc.backend)));
    }
    fail(ErrorCode::BackendUnavailable, std::string("this Facet was built without the ") +
                                            toString(desc.backend) + " backend (configure with FACET_WITH_" +
                                            (desc.backend == Backend::OpenGL ? "OPENGL" : "VULKAN") + "=ON)");
}

} // namespace

Device Device::create(const DeviceDesc& desc) {
    const DeviceDesc resolved = detail::resolveDeviceDesc(desc);
    return Device(createBackend(resolved), desc.shaderCompiler, *resolved.validation);
}

} // namespace facet

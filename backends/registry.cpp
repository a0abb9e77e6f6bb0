// The one place that knows every backend built into this Facet.
#include "facet/detail/backend_interface.hpp"
#include "facet/error.hpp"
#include "opengl/gl_device.hpp"

namespace facet {

std::vector<Backend> compiledBackends() {
    return {Backend::OpenGL};
}

namespace detail {

std::unique_ptr<DeviceBackend> createBackend(const DeviceDesc& desc) {
    switch (desc.backend) {
    case Backend::OpenGL:
        return std::make_unique<gl::GLDevice>(desc);
    case Backend::Vulkan:
        break;
    }
    fail(ErrorCode::BackendUnavailable,
         std::string("the ") + toString(desc.backend) + " backend is not built into this version of Facet");
}

} // namespace detail
} // namespace facet

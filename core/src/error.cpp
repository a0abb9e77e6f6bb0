#include "facet/error.hpp"

namespace facet {

const char* toString(ErrorCode code) {
    switch (code) {
    case ErrorCode::InvalidArgument:
        return "invalid argument";
    case ErrorCode::InvalidUsage:
        return "invalid usage";
    case ErrorCode::Unsupported:
        return "unsupported";
    case ErrorCode::BackendUnavailable:
        return "backend unavailable";
    case ErrorCode::ShaderCompilation:
        return "shader compilation";
    case ErrorCode::Io:
        return "i/o";
    case ErrorCode::DeviceFailure:
        return "device failure";
    case ErrorCode::OutOfMemory:
        return "out of memory";
    case ErrorCode::DeviceLost:
        return "device lost";
    }
    return "unknown";
}

void fail(ErrorCode code, const std::string& message) {
    throw Error(code, message);
}

} // namespace facet

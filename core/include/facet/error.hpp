// Facet reports every failure by throwing facet::Error; docs/architecture.md explains why.
#pragma once

#include <stdexcept>
#include <string>

namespace facet {

enum class ErrorCode {
    InvalidArgument,    // a description or argument the API rejects
    InvalidUsage,       // the RHI used in a wrong state or order (empty handle, draw without pipeline, ...)
    Unsupported,        // valid request the device cannot do (format, sample count, ...)
    BackendUnavailable, // the backend is not built in or its driver cannot start
    ShaderCompilation,  // preprocessing, compiling or linking a shader failed
    Io,                 // reading or writing a file failed
    DeviceFailure,      // the graphics API reported an error it cannot recover from
    OutOfMemory,        // the device or the host could not allocate a resource; others may still fit
    DeviceLost,         // the device was lost (driver reset, hang): destroy it and create a new one
};

const char* toString(ErrorCode code);

class Error : public std::runtime_error {
public:
    Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
    ErrorCode code() const noexcept { return code_; }

private:
    ErrorCode code_;
};

[[noreturn]] void fail(ErrorCode code, const std::string& message);

} // namespace facet

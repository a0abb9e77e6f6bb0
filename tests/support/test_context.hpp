// What every conformance case gets: a device of the backend under test with validation on, shaders from
// tests/conformance/shaders, and checks after the case that no object outlived it and no validation message
// was raised.
#pragma once

#include "facet/facet.hpp"

#include <functional>
#include <string>
#include <vector>

namespace facet::test {

// The backend this process tests: $FACET_TEST_BACKEND (opengl when unset).
Backend backendUnderTest();

// Log messages captured while a case runs, so that a failure can show them.
class LogCapture {
public:
    LogCapture();
    ~LogCapture();
    LogCapture(const LogCapture&) = delete;
    LogCapture& operator=(const LogCapture&) = delete;
    const std::vector<std::string>& messages() const { return messages_; }
    bool contains(const std::string& text) const;

private:
    std::vector<std::string> messages_;
    LogSink previous_;
};

struct Context {
    Device device;
    LogCapture* log;

    Shader shader(const std::string& file, const std::vector<ShaderDefine>& defines = {});
    Texture renderTarget(Format format, uint32_t width, uint32_t height, uint32_t samples = 1,
                         const std::string& name = "target");
    Buffer vertexBuffer(const void* data, uint64_t size, const std::string& name = "vertices");
    template <class T, size_t N>
    Buffer vertexBuffer(const T (&data)[N], const std::string& name = "vertices") {
        return vertexBuffer(data, sizeof data, name);
    }
    // Runs `record` in a fresh command list and submits it.
    void run(const std::function<void(CommandList&)>& record);
};

DeviceDesc testDeviceDesc();

// Runs one case: makes the context, runs the body, then requires zero live objects and zero validation
// messages.
void runCase(const std::function<void(Context&)>& body);

} // namespace facet::test

#define FACET_TEST_CONCAT_(a, b) a##b
#define FACET_TEST_CONCAT(a, b) FACET_TEST_CONCAT_(a, b)
#define FACET_CONFORMANCE_CASE_(fn, name, tags)                                                              \
    static void fn(::facet::test::Context& ctx);                                                             \
    TEST_CASE(name, tags) {                                                                                  \
        ::facet::test::runCase(fn);                                                                          \
    }                                                                                                        \
    static void fn([[maybe_unused]] ::facet::test::Context& ctx)
// A conformance case: written once, run on every backend (the process's backend comes from the environment).
#define CONFORMANCE_CASE(name, tags)                                                                         \
    FACET_CONFORMANCE_CASE_(FACET_TEST_CONCAT(conformanceCase_, __LINE__), name, tags)

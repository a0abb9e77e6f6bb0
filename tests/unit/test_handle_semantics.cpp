// Handle semantics in core alone, against a fake backend that keeps buffers in CPU memory and counts every
// release: copies clone, moves transfer, self-assignment is safe, every object is released exactly once.
#include "facet/detail/backend_interface.hpp"
#include "facet/error.hpp"
#include "test_context.hpp"

#include <catch2/catch.hpp>
#include <cstring>
#include <map>

using namespace facet;

namespace {

struct ReleaseLog {
    std::map<std::string, int> releases; // by object name
};

class FakeBuffer final : public detail::BufferObject {
public:
    FakeBuffer(detail::DeviceBackend& device, const BufferDesc& desc, ReleaseLog& log)
        : BufferObject(device, desc), bytes_(desc.size), log_(log) {}
    ~FakeBuffer() override { releaseOnce(); }
    void upload(uint64_t offset, const void* data, uint64_t size) override {
        std::memcpy(&bytes_[offset], data, size);
    }
    void read(uint64_t offset, void* out, uint64_t size) const override {
        std::memcpy(out, &bytes_[offset], size);
    }
    std::vector<std::byte> bytes_;

private:
    void releaseApiObject() noexcept override { ++log_.releases[name()]; }
    ReleaseLog& log_;
};

class FakeDevice final : public detail::DeviceBackend {
public:
    explicit FakeDevice(ReleaseLog& log) : log_(log) {}
    ~FakeDevice() override { releaseLiveObjects(); }
    Backend backend() const override { return Backend::OpenGL; }
    const Capabilities& capabilities() const override { return caps_; }
    std::unique_ptr<detail::BufferObject> createBuffer(const BufferDesc& d, const void* data) override {
        auto b = std::make_unique<FakeBuffer>(*this, d, log_);
        if (data) b->upload(0, data, d.size);
        return b;
    }
    std::unique_ptr<detail::BufferObject> cloneBuffer(const detail::BufferObject& source) override {
        ++clones;
        BufferDesc d = source.desc();
        d.name = source.name() + " (copy)";
        auto b = std::make_unique<FakeBuffer>(*this, d, log_);
        b->bytes_ = static_cast<const FakeBuffer&>(source).bytes_;
        return b;
    }
    std::unique_ptr<detail::TextureObject> createTexture(const TextureDesc&) override { return nullptr; }
    std::unique_ptr<detail::TextureObject> cloneTexture(const detail::TextureObject&) override {
        return nullptr;
    }
    std::shared_ptr<const detail::SamplerObject> createSampler(const SamplerDesc&) override {
        return nullptr;
    }
    std::shared_ptr<const detail::ShaderObject> createShader(const CompiledShader&) override {
        return nullptr;
    }
    std::shared_ptr<const detail::PipelineObject> createPipeline(const GraphicsPipelineDesc&) override {
        return nullptr;
    }
    std::shared_ptr<const detail::ComputePipelineObject>
    createComputePipeline(const ComputePipelineDesc&) override {
        return nullptr;
    }
    std::unique_ptr<detail::CommandListObject> createCommandList(const std::string&) override {
        return nullptr;
    }
    std::unique_ptr<detail::GpuTimerObject> createGpuTimer(const std::string&) override { return nullptr; }
    void submit(detail::CommandListObject&) override {}
    void waitIdle() override {}
    bool hasSwapchain() const override { return false; }
    Texture& acquireSwapchainTexture() override { throw Error(ErrorCode::InvalidUsage, "none"); }
    void present() override {}

    int clones = 0;

private:
    ReleaseLog& log_;
    Capabilities caps_;
};

Buffer makeBuffer(FakeDevice& device, const std::string& name, uint8_t fill) {
    const std::vector<std::byte> bytes(8, std::byte(fill));
    return Buffer(device.createBuffer({8, BufferUsage::Uniform, name}, bytes.data()));
}

} // namespace

TEST_CASE("copying a handle clones the object and assigning releases the old one once", "[handles]") {
    ReleaseLog log;
    {
        FakeDevice device(log);
        Buffer a = makeBuffer(device, "a", 1);
        Buffer b = a;
        CHECK(device.clones == 1);
        CHECK(device.stats().liveObjects(ObjectKind::Buffer) == 2);
        CHECK(b.desc().name == "a (copy)");
        a.upload(std::vector<std::byte>(8, std::byte{9}).data(), 8);
        CHECK(b.read() == std::vector<std::byte>(8, std::byte{1}));
        Buffer c = makeBuffer(device, "c", 3);
        c = b; // c's old object goes, a clone of b takes its place
        CHECK(log.releases["c"] == 1);
        CHECK(device.stats().liveObjects(ObjectKind::Buffer) == 3);
    }
    CHECK(log.releases["a"] == 1);
    CHECK(log.releases["a (copy)"] == 1);
    CHECK(log.releases["a (copy) (copy)"] == 1);
}

TEST_CASE("moves transfer ownership without cloning and self-assignment is a no-op", "[handles]") {
    ReleaseLog log;
    FakeDevice device(log);
    Buffer a = makeBuffer(device, "a", 1);
    Buffer b = std::move(a);
    CHECK(device.clones == 0);
    CHECK_FALSE(a.valid()); // NOLINT(bugprone-use-after-move)
    CHECK_THROWS_AS(a.desc(), Error);
    Buffer& alias = b;
    b = alias;
    b = std::move(alias);
    CHECK(device.clones == 0);
    CHECK(b.read() == std::vector<std::byte>(8, std::byte{1}));
    b = Buffer();
    CHECK(log.releases["a"] == 1);
    CHECK(device.stats().totalLiveObjects() == 0);
}

TEST_CASE("objects outliving their device are released by it once, and their handles then refuse use",
          "[handles]") {
    ReleaseLog log;
    test::LogCapture messages;
    Buffer survivor;
    {
        FakeDevice device(log);
        survivor = makeBuffer(device, "survivor", 5);
    }
    CHECK(log.releases["survivor"] == 1);
    CHECK(messages.contains("Buffer 'survivor'"));
    try {
        survivor.read();
        FAIL("read after the device died");
    } catch (const Error& e) {
        CHECK(e.code() == ErrorCode::InvalidUsage);
        CHECK_THAT(std::string(e.what()), Catch::Matchers::Contains("used after its device was destroyed"));
    }
    survivor = Buffer(); // destroying the disarmed handle releases nothing twice
    CHECK(log.releases["survivor"] == 1);
}

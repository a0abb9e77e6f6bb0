// A compact binary form of CompiledShader for the disk cache. Reading never trusts the bytes: every length is
// checked against what is left, and any inconsistency yields nullopt.
#include "shader_stages.hpp"

#include <cstring>

namespace facet::shader {
namespace {

class Writer {
public:
    void u32(uint32_t v) { raw(&v, 4); }
    void u8(uint8_t v) { raw(&v, 1); }
    void str(const std::string& s) {
        u32(static_cast<uint32_t>(s.size()));
        raw(s.data(), s.size());
    }
    void words(const std::vector<uint32_t>& w) {
        u32(static_cast<uint32_t>(w.size()));
        raw(w.data(), w.size() * 4);
    }
    void type(const ShaderType& t) {
        u8(static_cast<uint8_t>(t.base));
        u32(t.vecSize);
        u32(t.columns);
        u32(t.arraySize);
    }
    void members(const std::vector<BlockMember>& ms) {
        u32(static_cast<uint32_t>(ms.size()));
        for (const BlockMember& m : ms) {
            str(m.name);
            u32(m.offset);
            u32(m.size);
            type(m.type);
        }
    }
    std::vector<uint8_t> bytes;

private:
    void raw(const void* p, size_t n) {
        const auto* b = static_cast<const uint8_t*>(p);
        bytes.insert(bytes.end(), b, b + n);
    }
};

class Reader {
public:
    explicit Reader(const std::vector<uint8_t>& b) : bytes_(b) {}
    bool ok() const { return ok_; }
    bool atEnd() const { return pos_ == bytes_.size(); }
    uint32_t u32() {
        uint32_t v = 0;
        raw(&v, 4);
        return v;
    }
    uint8_t u8() {
        uint8_t v = 0;
        raw(&v, 1);
        return v;
    }
    std::string str() {
        const uint32_t n = u32();
        if (!fits(n)) return {};
        std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
        pos_ += n;
        return s;
    }
    std::vector<uint32_t> words() {
        const uint32_t n = u32();
        if (!fits(uint64_t(n) * 4)) return {};
        std::vector<uint32_t> w(n);
        raw(w.data(), size_t(n) * 4);
        return w;
    }
    ShaderType type() {
        ShaderType t;
        const uint8_t base = u8();
        if (base > static_cast<uint8_t>(ShaderBaseType::Other)) ok_ = false;
        t.base = static_cast<ShaderBaseType>(base);
        t.vecSize = u32();
        t.columns = u32();
        t.arraySize = u32();
        return t;
    }
    std::vector<BlockMember> members() {
        std::vector<BlockMember> ms(count());
        for (BlockMember& m : ms) {
            m.name = str();
            m.offset = u32();
            m.size = u32();
            m.type = type();
        }
        return ms;
    }
    ImageDimension dimension() {
        const uint8_t d = u8();
        if (d > static_cast<uint8_t>(ImageDimension::CubeArray)) ok_ = false;
        return static_cast<ImageDimension>(d);
    }
    Format format() {
        const uint8_t f = u8();
        if (f >= kFormatCount) ok_ = false;
        return static_cast<Format>(f);
    }
    // An element count, bounded by the bytes left so that a corrupt count cannot allocate without limit.
    uint32_t count() {
        const uint32_t n = u32();
        if (!fits(n)) return 0;
        return n;
    }

private:
    bool fits(uint64_t n) {
        if (ok_ && n <= bytes_.size() - pos_) return true;
        ok_ = false;
        return false;
    }
    void raw(void* p, size_t n) {
        if (!fits(n)) return;
        std::memcpy(p, bytes_.data() + pos_, n);
        pos_ += n;
    }
    const std::vector<uint8_t>& bytes_;
    size_t pos_ = 0;
    bool ok_ = true;
};

} // namespace

std::vector<uint8_t> serialize(const CompiledShader& shader) {
    Writer w;
    w.u8(static_cast<uint8_t>(shader.target));
    w.u32(static_cast<uint32_t>(shader.stages.size()));
    for (const ShaderStageCode& stage : shader.stages) {
        w.u8(static_cast<uint8_t>(stage.stage));
        w.words(stage.spirv);
        w.str(stage.glsl);
    }
    const ShaderReflection& r = shader.reflection;
    w.u32(static_cast<uint32_t>(r.vertexInputs.size()));
    for (const VertexInput& v : r.vertexInputs) {
        w.str(v.name);
        w.u32(v.location);
        w.type(v.type);
    }
    w.u32(static_cast<uint32_t>(r.uniformBlocks.size()));
    for (const UniformBlock& b : r.uniformBlocks) {
        w.str(b.name);
        w.str(b.instanceName);
        w.u32(b.set);
        w.u32(b.binding);
        w.u32(b.size);
        w.members(b.members);
        w.u32(static_cast<uint32_t>(b.stages));
        w.u32(b.glBinding);
    }
    w.u32(static_cast<uint32_t>(r.sampledImages.size()));
    for (const SampledImage& i : r.sampledImages) {
        w.str(i.name);
        w.u32(i.set);
        w.u32(i.binding);
        w.u8(static_cast<uint8_t>(i.dimension));
        w.u8(i.depthCompare);
        w.u32(static_cast<uint32_t>(i.stages));
        w.u32(i.glBinding);
    }
    w.u32(static_cast<uint32_t>(r.storageBlocks.size()));
    for (const StorageBlock& b : r.storageBlocks) {
        w.str(b.name);
        w.str(b.instanceName);
        w.u32(b.set);
        w.u32(b.binding);
        w.u32(b.size);
        w.u32(b.runtimeArrayStride);
        w.u8(b.readable);
        w.u8(b.writable);
        w.members(b.members);
        w.u32(static_cast<uint32_t>(b.stages));
        w.u32(b.glBinding);
    }
    w.u32(static_cast<uint32_t>(r.storageImages.size()));
    for (const StorageImage& i : r.storageImages) {
        w.str(i.name);
        w.u32(i.set);
        w.u32(i.binding);
        w.u8(static_cast<uint8_t>(i.dimension));
        w.u8(static_cast<uint8_t>(i.format));
        w.u8(i.readable);
        w.u8(i.writable);
        w.u32(static_cast<uint32_t>(i.stages));
        w.u32(i.glBinding);
    }
    w.u8(r.pushConstants.has_value());
    if (r.pushConstants) {
        w.u32(r.pushConstants->size);
        w.members(r.pushConstants->members);
        w.u32(static_cast<uint32_t>(r.pushConstants->stages));
        w.u32(r.pushConstants->glBinding);
    }
    w.u32(r.colorOutputs);
    for (uint32_t size : r.workgroupSize) w.u32(size);
    w.u32(r.sharedMemoryBytes);
    return std::move(w.bytes);
}

std::optional<CompiledShader> deserialize(const std::vector<uint8_t>& bytes) {
    Reader r(bytes);
    CompiledShader shader;
    const uint8_t target = r.u8();
    if (target > static_cast<uint8_t>(ShaderTarget::OpenGL)) return std::nullopt;
    shader.target = static_cast<ShaderTarget>(target);
    shader.stages.resize(r.count());
    for (ShaderStageCode& stage : shader.stages) {
        const uint8_t s = r.u8();
        if (s > static_cast<uint8_t>(ShaderStage::Compute)) return std::nullopt;
        stage.stage = static_cast<ShaderStage>(s);
        stage.spirv = r.words();
        stage.glsl = r.str();
    }
    ShaderReflection& refl = shader.reflection;
    refl.vertexInputs.resize(r.count());
    for (VertexInput& v : refl.vertexInputs) {
        v.name = r.str();
        v.location = r.u32();
        v.type = r.type();
    }
    refl.uniformBlocks.resize(r.count());
    for (UniformBlock& b : refl.uniformBlocks) {
        b.name = r.str();
        b.instanceName = r.str();
        b.set = r.u32();
        b.binding = r.u32();
        b.size = r.u32();
        b.members = r.members();
        b.stages = static_cast<ShaderStageBits>(r.u32());
        b.glBinding = r.u32();
    }
    refl.sampledImages.resize(r.count());
    for (SampledImage& i : refl.sampledImages) {
        i.name = r.str();
        i.set = r.u32();
        i.binding = r.u32();
        i.dimension = r.dimension();
        i.depthCompare = r.u8() != 0;
        i.stages = static_cast<ShaderStageBits>(r.u32());
        i.glBinding = r.u32();
    }
    refl.storageBlocks.resize(r.count());
    for (StorageBlock& b : refl.storageBlocks) {
        b.name = r.str();
        b.instanceName = r.str();
        b.set = r.u32();
        b.binding = r.u32();
        b.size = r.u32();
        b.runtimeArrayStride = r.u32();
        b.readable = r.u8() != 0;
        b.writable = r.u8() != 0;
        b.members = r.members();
        b.stages = static_cast<ShaderStageBits>(r.u32());
        b.glBinding = r.u32();
    }
    refl.storageImages.resize(r.count());
    for (StorageImage& i : refl.storageImages) {
        i.name = r.str();
        i.set = r.u32();
        i.binding = r.u32();
        i.dimension = r.dimension();
        i.format = r.format();
        i.readable = r.u8() != 0;
        i.writable = r.u8() != 0;
        i.stages = static_cast<ShaderStageBits>(r.u32());
        i.glBinding = r.u32();
    }
    if (r.u8()) {
        PushConstantBlock pc;
        pc.size = r.u32();
        pc.members = r.members();
        pc.stages = static_cast<ShaderStageBits>(r.u32());
        pc.glBinding = r.u32();
        refl.pushConstants = std::move(pc);
    }
    refl.colorOutputs = r.u32();
    for (uint32_t& size : refl.workgroupSize) size = r.u32();
    refl.sharedMemoryBytes = r.u32();
    if (!r.ok() || !r.atEnd()) return std::nullopt;
    return shader;
}

} // namespace facet::shader

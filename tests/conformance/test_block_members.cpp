// Every member type a block can hold reaches the shader as the CPU wrote it, by each of the three ways data
// reaches a shader (push constants, std140 uniform blocks, std430 storage blocks), in the vertex, fragment
// and compute stages. The shader (block_members.glsl) copies each component into a storage buffer; the CPU
// side places each component where the GLSL layout rules say, computed here from those rules rather than
// taken from reflection, and compares word by word.
#include "conformance_helpers.hpp"

#include <cstring>
#include <sstream>

using namespace facet;
using namespace facet::test;

namespace {

constexpr BufferUsage kStorage = BufferUsage::Storage | BufferUsage::TransferSrc | BufferUsage::TransferDst;

enum class Way { PushConstants, UniformBlock, StorageBlock };
enum class Stage { Vertex, Fragment, Compute };

const char* toString(Way way) {
    return way == Way::PushConstants  ? "push constants"
           : way == Way::UniformBlock ? "std140 uniform block"
                                      : "std430 storage block";
}
const char* toString(Stage stage) {
    return stage == Stage::Vertex ? "vertex" : stage == Stage::Fragment ? "fragment" : "compute";
}

// One member as the shader declares it.
struct Field {
    std::string name;
    ShaderBaseType base = ShaderBaseType::Float;
    uint32_t vecSize = 1;
    uint32_t columns = 1;
    uint32_t arraySize = 1;
    std::vector<Field> fields; // base == Struct
};

constexpr ShaderBaseType F = ShaderBaseType::Float, I = ShaderBaseType::Int, U = ShaderBaseType::UInt,
                         B = ShaderBaseType::Bool, S = ShaderBaseType::Struct;

Field matrix(std::string name, uint32_t columns, uint32_t rows) {
    return {std::move(name), F, rows, columns};
}
Field array(std::string name, ShaderBaseType base, uint32_t vecSize, uint32_t count) {
    return {std::move(name), base, vecSize, 1, count};
}

// block_members.glsl's groups, in the same order.
std::vector<Field> group(int number) {
    switch (number) {
    case 1:
        return {{"step", I, 2}, {"size", I, 2}, {"i1", I, 1}, {"i3", I, 3},  {"i4", I, 4},
                {"u1", U, 1},   {"u2", U, 2},   {"u3", U, 3}, {"u1b", U, 1}, {"u4", U, 4}};
    case 2:
        return {{"f1", F, 1}, {"f2", F, 2},  {"f3", F, 3},  {"f1b", F, 1},
                {"f4", F, 4}, {"f2b", F, 2}, {"f1c", F, 1}, {"f3b", F, 3}};
    case 3:
        return {matrix("m2", 2, 2), matrix("m4", 4, 4), matrix("m24", 2, 4), {"after", F, 1}};
    case 4:
        return {array("fa", F, 1, 3), array("va", F, 2, 2), array("ia", I, 1, 2), array("ua", U, 4, 2),
                array("v4a", F, 4, 2)};
    case 5:
        return {matrix("m3", 3, 3), matrix("m23", 2, 3), matrix("m32", 3, 2), {"after", F, 1}};
    case 6: {
        Field inner{"inner", S};
        inner.fields = {{"x", F, 1}, {"v", F, 3}, {"k", I, 1}, {"p", U, 2}};
        return {{"b1", B, 1}, {"b2", B, 1}, inner, {"tail", F, 1}, array("i3a", I, 3, 2), {"b3", B, 1}};
    }
    default:
        return {array("data", F, 4, 8)};
    }
}
constexpr int kGroups = 7;

// ---- The GLSL layout rules (GLSL 4.50 section 7.6.2.2), std140 and std430

uint32_t roundUp(uint32_t value, uint32_t alignment) {
    return (value + alignment - 1) / alignment * alignment;
}

struct Extent {
    uint32_t alignment = 4;
    uint32_t size = 0;
};

Extent structExtent(const std::vector<Field>& fields, bool std140);

// A vector of n 4-byte components: 4, 8, 16, 16 bytes aligned.
Extent vectorExtent(uint32_t n) {
    return {n == 1 ? 4u : n == 2 ? 8u : 16u, 4 * n};
}

// One array element: a vector, a struct, or a matrix (an array of column vectors).
Extent elementExtent(const Field& f, bool std140, uint32_t* columnStride = nullptr) {
    if (f.base == S) return structExtent(f.fields, std140);
    const Extent column = vectorExtent(f.vecSize);
    if (f.columns == 1) return column;
    const uint32_t alignment = std140 ? roundUp(column.alignment, 16) : column.alignment;
    const uint32_t stride = roundUp(column.size, alignment);
    if (columnStride) *columnStride = stride;
    return {alignment, stride * f.columns};
}

// The member whole, arrays included; `stride` receives the distance between its array elements.
Extent memberExtent(const Field& f, bool std140, uint32_t* stride = nullptr) {
    Extent e = elementExtent(f, std140);
    if (f.arraySize == 1) return e;
    const uint32_t alignment = std140 ? roundUp(e.alignment, 16) : e.alignment;
    const uint32_t elementStride = roundUp(e.size, alignment);
    if (stride) *stride = elementStride;
    return {alignment, elementStride * f.arraySize};
}

uint32_t memberOffset(uint32_t end, const Field& f, bool std140) {
    return roundUp(end, memberExtent(f, std140).alignment);
}

// Where the last member ends: a block's size (a struct's is rounded up to its alignment).
uint32_t membersEnd(const std::vector<Field>& fields, bool std140) {
    uint32_t end = 0;
    for (const Field& f : fields) end = memberOffset(end, f, std140) + memberExtent(f, std140).size;
    return end;
}

Extent structExtent(const std::vector<Field>& fields, bool std140) {
    uint32_t alignment = 4;
    for (const Field& f : fields) alignment = std::max(alignment, memberExtent(f, std140).alignment);
    if (std140) alignment = roundUp(alignment, 16);
    return {alignment, roundUp(membersEnd(fields, std140), alignment)};
}

// One 32-bit component of a member, in the order the shader copies them.
struct Component {
    uint32_t offset;
    ShaderBaseType base;
    std::string label; // "i3.y", "fa[2]", "inner.v.z", "m23[1].z"
};

void components(const std::vector<Field>& fields, uint32_t base, bool std140, const std::string& prefix,
                std::vector<Component>& out) {
    uint32_t end = 0;
    for (const Field& f : fields) {
        const uint32_t offset = base + memberOffset(end, f, std140);
        uint32_t arrayStride = 0, columnStride = 0;
        end = offset - base + memberExtent(f, std140, &arrayStride).size;
        elementExtent(f, std140, &columnStride);
        for (uint32_t e = 0; e < f.arraySize; ++e) {
            const uint32_t element = offset + e * arrayStride;
            const std::string name =
                prefix + f.name + (f.arraySize > 1 ? "[" + std::to_string(e) + "]" : std::string());
            if (f.base == S) {
                components(f.fields, element, std140, name + ".", out);
                continue;
            }
            for (uint32_t c = 0; c < f.columns; ++c)
                for (uint32_t i = 0; i < f.vecSize; ++i) {
                    std::string label = name + (f.columns > 1 ? "[" + std::to_string(c) + "]" : "");
                    if (f.vecSize > 1) label += std::string(".") + "xyzw"[i];
                    out.push_back({element + c * columnStride + 4 * i, f.base, label});
                }
        }
    }
}

// A value no other component of the block has, of the component's type; `seed` makes a second set.
uint32_t componentValue(const Component& c, size_t index, uint32_t seed) {
    const auto n = static_cast<uint32_t>(index) + 64 * seed;
    switch (c.base) {
    case ShaderBaseType::Float: {
        const float value = (n % 2 ? -1.0f : 1.0f) * (0.25f + 1.5f * float(n));
        uint32_t bits;
        std::memcpy(&bits, &value, 4);
        return bits;
    }
    case ShaderBaseType::Int:
        return static_cast<uint32_t>(-1000 - static_cast<int32_t>(n));
    case ShaderBaseType::Bool:
        return (n + seed) % 2; // true and false both appear
    default:
        return 0x80000000u + 7 * n;
    }
}

// The block's bytes: every component's value where the rules put it, and a pattern in the padding between,
// so that reading padding shows.
std::vector<std::byte> blockBytes(const std::vector<Component>& list, uint32_t size, uint32_t seed) {
    std::vector<std::byte> bytes(size, std::byte{0xab});
    for (size_t i = 0; i < list.size(); ++i) {
        const uint32_t value = componentValue(list[i], i, seed);
        std::memcpy(bytes.data() + list[i].offset, &value, 4);
    }
    return bytes;
}

std::vector<uint32_t> expectedWords(const std::vector<Component>& list, const std::vector<std::byte>& bytes) {
    std::vector<uint32_t> out(list.size());
    for (size_t i = 0; i < list.size(); ++i) {
        std::memcpy(&out[i], bytes.data() + list[i].offset, 4);
        if (list[i].base == B) out[i] = out[i] != 0;
    }
    return out;
}

// "" when equal, else each differing component with what it should be and what it was.
std::string differences(const std::vector<Component>& list, const std::vector<uint32_t>& expected,
                        const std::vector<uint32_t>& got) {
    std::ostringstream out;
    for (size_t i = 0; i < list.size(); ++i)
        if (expected[i] != got[i])
            out << list[i].label << " (offset " << list[i].offset << "): expected 0x" << std::hex
                << expected[i] << ", got 0x" << got[i] << std::dec << "\n";
    return out.str();
}

std::vector<uint32_t> wordsOf(const Buffer& buffer, size_t count) {
    const std::vector<std::byte> bytes = buffer.read(0, count * 4);
    std::vector<uint32_t> out(count);
    std::memcpy(out.data(), bytes.data(), count * 4);
    return out;
}

const std::vector<BlockMember>& reflectedMembers(const ShaderReflection& r, Way way) {
    if (way == Way::PushConstants) return r.pushConstants.value().members;
    if (way == Way::UniformBlock) return r.findUniformBlock("Members")->members;
    return r.findStorageBlock("Members")->members;
}

// Records the copy once with `first`, then once more with `second` (the same for uniform and storage blocks;
// for push constants, `first` with one member changed, pushed alone at its offset), each into its own buffer.
struct Copies {
    Buffer first, second;
};

Copies runCopies(Context& ctx, Stage stage, Way way, const Shader& shader,
                 const std::vector<std::byte>& first, const std::vector<std::byte>& changed,
                 uint32_t changedOffset, uint32_t changedSize, size_t words) {
    Copies out{ctx.device.createBuffer({words * 4, kStorage, "first copy"}),
               ctx.device.createBuffer({words * 4, kStorage, "second copy"})};
    const BufferUsage usage = way == Way::UniformBlock ? BufferUsage::Uniform : BufferUsage::Storage;
    Buffer block;
    if (way != Way::PushConstants)
        block = ctx.device.createBuffer({first.size(), usage, "members"}, first.data());
    auto bindInputs = [&](CommandList& cmd) {
        if (way == Way::UniformBlock) cmd.bindUniformBuffer("Members", block);
        if (way == Way::StorageBlock) cmd.bindStorageBuffer("Members", block);
        if (way == Way::PushConstants) cmd.pushConstants(first.data(), static_cast<uint32_t>(first.size()));
    };
    auto update = [&](CommandList& cmd) {
        if (way == Way::PushConstants)
            cmd.pushConstants(changed.data() + changedOffset, changedSize, changedOffset);
    };
    if (stage == Stage::Compute) {
        const ComputePipeline pipeline = ctx.device.createComputePipeline({&shader, "copy members"});
        ctx.run([&](CommandList& cmd) {
            cmd.bindComputePipeline(pipeline);
            bindInputs(cmd);
            cmd.bindStorageBuffer("Copied", out.first);
            cmd.dispatch(1);
            update(cmd);
            cmd.bindStorageBuffer("Copied", out.second);
            cmd.dispatch(1);
        });
        return out;
    }
    const GraphicsPipeline pipeline =
        ctx.device.createGraphicsPipeline(pipelineDesc(shader, {Format::RGBA8_UNORM}, {}, "copy members"));
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, 1, 1);
    ctx.run([&](CommandList& cmd) {
        cmd.beginRenderPass(colorPass(target));
        cmd.bindPipeline(pipeline);
        bindInputs(cmd);
        cmd.bindStorageBuffer("Copied", out.first);
        cmd.draw(3);
        update(cmd);
        cmd.bindStorageBuffer("Copied", out.second);
        cmd.draw(3);
        cmd.endRenderPass();
    });
    return out;
}

void checkEveryGroup(Context& ctx, Way way) {
    const bool std140 = way == Way::UniformBlock;
    for (const Stage stage : {Stage::Compute, Stage::Vertex, Stage::Fragment})
        for (int number = 1; number <= kGroups; ++number) {
            INFO(toString(way) << ", " << toString(stage) << " stage, group " << number
                               << " of block_members.glsl");
            std::vector<ShaderDefine> defines{{"GROUP", std::to_string(number)}};
            if (way == Way::PushConstants) defines.push_back({"PUSH"});
            if (way == Way::UniformBlock) defines.push_back({"UNIFORM"});
            if (stage == Stage::Vertex) defines.push_back({"IN_VERTEX"});
            const Shader shader = ctx.shader(stage == Stage::Compute ? "block_members_compute.glsl"
                                                                     : "block_members_graphics.glsl",
                                             defines);

            const std::vector<Field> fields = group(number);
            std::vector<Component> list;
            components(fields, 0, std140, "", list);
            const uint32_t size = membersEnd(fields, std140);
            // Reflection places each member where the rules do.
            const std::vector<BlockMember>& reflected = reflectedMembers(shader.reflection(), way);
            REQUIRE(reflected.size() == fields.size());
            uint32_t end = 0;
            for (size_t i = 0; i < fields.size(); ++i) {
                INFO("member " << fields[i].name);
                CHECK(reflected[i].name == fields[i].name);
                CHECK(reflected[i].offset == memberOffset(end, fields[i], std140));
                end = memberOffset(end, fields[i], std140) + memberExtent(fields[i], std140).size;
            }
            if (way == Way::PushConstants) {
                CHECK(shader.reflection().pushConstants->size == size);
                CHECK(shader.reflection().pushConstants->size <= kMaxPushConstantBytes);
                if (number == kGroups)
                    CHECK(shader.reflection().pushConstants->size == kMaxPushConstantBytes);
            }

            // The second copy sees the middle member changed; for push constants it alone is pushed again.
            const std::vector<std::byte> first = blockBytes(list, size, 0);
            std::vector<std::byte> changed = first;
            const Field& middle = fields[fields.size() / 2];
            uint32_t changedOffset = 0;
            for (size_t i = 0, e = 0; i <= fields.size() / 2; ++i) {
                changedOffset = memberOffset(uint32_t(e), fields[i], std140);
                e = changedOffset + memberExtent(fields[i], std140).size;
            }
            const uint32_t changedSize = memberExtent(middle, std140).size;
            const std::vector<std::byte> second = blockBytes(list, size, 1);
            std::memcpy(changed.data() + changedOffset, second.data() + changedOffset, changedSize);
            const bool copiesChange = way == Way::PushConstants;

            const Copies copies =
                runCopies(ctx, stage, way, shader, first, changed, changedOffset, changedSize, list.size());
            const std::vector<uint32_t> firstExpected = expectedWords(list, first);
            CHECK(differences(list, firstExpected, wordsOf(copies.first, list.size())) == "");
            const std::vector<uint32_t> secondExpected = expectedWords(list, copiesChange ? changed : first);
            INFO("after pushing member " << middle.name << " alone at offset " << changedOffset);
            CHECK(differences(list, secondExpected, wordsOf(copies.second, list.size())) == "");
            if (copiesChange) CHECK(secondExpected != firstExpected);
        }
}

} // namespace

CONFORMANCE_CASE("push constants of every member type reach every stage as written",
                 "[push-constants][block-members]") {
    checkEveryGroup(ctx, Way::PushConstants);
}

CONFORMANCE_CASE("std140 uniform blocks of every member type reach every stage as written",
                 "[uniform][block-members]") {
    checkEveryGroup(ctx, Way::UniformBlock);
}

CONFORMANCE_CASE("std430 storage blocks of every member type reach every stage as written",
                 "[storage][block-members]") {
    checkEveryGroup(ctx, Way::StorageBlock);
}

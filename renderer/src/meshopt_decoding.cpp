#include "meshopt_decoding.hpp"

#include <algorithm>
#include <meshoptimizer.h>
#include <optional>
#include <vector>

namespace facet::renderer::detail {
namespace {

// No compressed byte of meshoptimizer's codecs stands for more decoded ones than this (the vertex codec's
// best case is 64: two header bits per 16-byte group), so a view that claims more was not made by them, and a
// file cannot make the loader allocate more than this times its size.
constexpr uint64_t kMaxExpansion = 256;

enum class Mode { Attributes, Triangles, Indices };
enum class Filter { None, Octahedral, Quaternion, Exponential };

struct CompressedView {
    size_t view = 0;
    size_t source = 0;
    uint64_t sourceOffset = 0, sourceLength = 0, count = 0, stride = 0;
    Mode mode = Mode::Attributes;
    Filter filter = Filter::None;
};

// An integer member of at least 0: `fallback` when absent, nothing when not such a number (or absent without
// one).
std::optional<uint64_t> unsignedMember(const tinygltf::Value& object, const char* name,
                                       std::optional<uint64_t> fallback = std::nullopt) {
    if (!object.Has(name)) return fallback;
    const tinygltf::Value& v = object.Get(name);
    if (!v.IsInt() || v.GetNumberAsInt() < 0) return std::nullopt;
    return uint64_t(v.GetNumberAsInt());
}

std::string readView(const tinygltf::Model& model, size_t index, CompressedView& out) {
    const std::string what = "bufferView " + std::to_string(index) + " EXT_meshopt_compression";
    const tinygltf::Value& e = model.bufferViews[index].extensions.at("EXT_meshopt_compression");
    if (!e.IsObject()) return what + " is not an object";
    const auto buffer = unsignedMember(e, "buffer"), offset = unsignedMember(e, "byteOffset", 0),
               length = unsignedMember(e, "byteLength"), stride = unsignedMember(e, "byteStride"),
               count = unsignedMember(e, "count");
    for (const auto& [value, name] : {std::pair{buffer, "buffer"},
                                      {offset, "byteOffset"},
                                      {length, "byteLength"},
                                      {stride, "byteStride"},
                                      {count, "count"}})
        if (!value) return what + "." + name + " is missing or not a non-negative integer";
    out = {index, size_t(*buffer), *offset, *length, *count, *stride};
    const std::string mode =
        e.Has("mode") && e.Get("mode").IsString() ? e.Get("mode").Get<std::string>() : "";
    if (mode == "ATTRIBUTES")
        out.mode = Mode::Attributes;
    else if (mode == "TRIANGLES")
        out.mode = Mode::Triangles;
    else if (mode == "INDICES")
        out.mode = Mode::Indices;
    else
        return what + ".mode is '" + mode + "', not ATTRIBUTES, TRIANGLES or INDICES";
    const std::string filter =
        e.Has("filter") ? (e.Get("filter").IsString() ? e.Get("filter").Get<std::string>() : "?") : "NONE";
    if (filter == "NONE")
        out.filter = Filter::None;
    else if (filter == "OCTAHEDRAL")
        out.filter = Filter::Octahedral;
    else if (filter == "QUATERNION")
        out.filter = Filter::Quaternion;
    else if (filter == "EXPONENTIAL")
        out.filter = Filter::Exponential;
    else
        return what + ".filter is '" + filter + "', not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL";
    // The extension's own constraints on stride and count per mode and filter.
    if (out.mode == Mode::Attributes && (out.stride == 0 || out.stride % 4 != 0 || out.stride > 256))
        return what + ": byteStride " + std::to_string(out.stride) +
               " of ATTRIBUTES is not a multiple of 4 up to 256";
    if (out.mode != Mode::Attributes && out.stride != 2 && out.stride != 4)
        return what + ": byteStride " + std::to_string(out.stride) + " of " + mode + " is neither 2 nor 4";
    if (out.mode == Mode::Triangles && out.count % 3 != 0)
        return what + ": count " + std::to_string(out.count) + " of TRIANGLES is not a multiple of 3";
    if (out.filter != Filter::None && out.mode != Mode::Attributes)
        return what + ": filter " + filter + " on " + mode + " (filters apply to ATTRIBUTES only)";
    if ((out.filter == Filter::Octahedral && out.stride != 4 && out.stride != 8) ||
        (out.filter == Filter::Quaternion && out.stride != 8))
        return what + ": byteStride " + std::to_string(out.stride) + " does not fit filter " + filter;
    const tinygltf::BufferView& view = model.bufferViews[index];
    if (out.count > view.byteLength / out.stride)
        return what + ": " + std::to_string(out.count) + " elements of " + std::to_string(out.stride) +
               " bytes do not fit the buffer view's " + std::to_string(view.byteLength);
    if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
        return what + ": the buffer view's buffer " + std::to_string(view.buffer) + " does not exist";
    if (out.source >= model.buffers.size())
        return what + " names buffer " + std::to_string(out.source) + ", which does not exist";
    const std::vector<unsigned char>& source = model.buffers[out.source].data;
    if (out.sourceOffset > source.size() || out.sourceLength > source.size() - out.sourceOffset)
        return what + ": bytes " + std::to_string(out.sourceOffset) + " + " +
               std::to_string(out.sourceLength) + " reach beyond buffer " + std::to_string(out.source) +
               "'s " + std::to_string(source.size());
    if (out.count * out.stride > kMaxExpansion * out.sourceLength + 4096)
        return what + ": " + std::to_string(out.sourceLength) + " compressed bytes cannot hold " +
               std::to_string(out.count * out.stride);
    return {};
}

// Gives each fallback buffer the bytes its views reach, zeroed. A view into one that is not compressed has no
// data anywhere.
std::string sizeFallbacks(tinygltf::Model& model, const FallbackBuffers& fallbacks,
                          const std::vector<CompressedView>& compressed) {
    for (const auto& [index, declared] : fallbacks) {
        uint64_t reach = 0;
        for (size_t v = 0; v < model.bufferViews.size(); ++v) {
            const tinygltf::BufferView& view = model.bufferViews[v];
            if (view.buffer < 0 || size_t(view.buffer) != index) continue;
            if (!view.extensions.count("EXT_meshopt_compression"))
                return "bufferView " + std::to_string(v) + " lies in buffer " + std::to_string(index) +
                       ", an EXT_meshopt_compression fallback without data, and is not compressed";
            reach = std::max<uint64_t>(reach, uint64_t(view.byteOffset) + view.byteLength);
        }
        if (reach > declared)
            return "buffer " + std::to_string(index) + ": its buffer views reach byte " +
                   std::to_string(reach) + ", beyond its byteLength " + std::to_string(declared);
        for (const CompressedView& c : compressed)
            if (c.source == index)
                return "bufferView " + std::to_string(c.view) + " EXT_meshopt_compression reads buffer " +
                       std::to_string(index) + ", a fallback without data";
        model.buffers[index].data.assign(size_t(reach), 0);
    }
    return {};
}

std::string decodeView(tinygltf::Model& model, const CompressedView& c) {
    const tinygltf::BufferView& view = model.bufferViews[c.view];
    std::vector<unsigned char>& target = model.buffers[size_t(view.buffer)].data;
    const std::string what = "bufferView " + std::to_string(c.view) + " EXT_meshopt_compression";
    if (view.byteOffset > target.size() || c.count * c.stride > target.size() - view.byteOffset)
        return what + ": its decoded bytes reach beyond buffer " + std::to_string(view.buffer);
    unsigned char* destination = target.data() + view.byteOffset;
    const unsigned char* source = model.buffers[c.source].data.data() + c.sourceOffset;
    int status = 0;
    switch (c.mode) {
    case Mode::Attributes:
        status = meshopt_decodeVertexBuffer(destination, c.count, c.stride, source, c.sourceLength);
        break;
    case Mode::Triangles:
        status = meshopt_decodeIndexBuffer(destination, c.count, c.stride, source, c.sourceLength);
        break;
    case Mode::Indices:
        status = meshopt_decodeIndexSequence(destination, c.count, c.stride, source, c.sourceLength);
        break;
    }
    if (status != 0)
        return what + ": its " + std::to_string(c.sourceLength) +
               " bytes do not decode (meshoptimizer error " + std::to_string(status) + ")";
    switch (c.filter) {
    case Filter::None:
        break;
    case Filter::Octahedral:
        meshopt_decodeFilterOct(destination, c.count, c.stride);
        break;
    case Filter::Quaternion:
        meshopt_decodeFilterQuat(destination, c.count, c.stride);
        break;
    case Filter::Exponential:
        meshopt_decodeFilterExp(destination, c.count, c.stride);
        break;
    }
    return {};
}

} // namespace

std::string decodeMeshoptViews(tinygltf::Model& model, const FallbackBuffers& fallbacks) {
    std::vector<CompressedView> compressed;
    for (size_t v = 0; v < model.bufferViews.size(); ++v) {
        if (!model.bufferViews[v].extensions.count("EXT_meshopt_compression")) continue;
        if (const std::string problem = readView(model, v, compressed.emplace_back()); !problem.empty())
            return problem;
    }
    if (const std::string problem = sizeFallbacks(model, fallbacks, compressed); !problem.empty())
        return problem;
    for (const CompressedView& c : compressed)
        if (const std::string problem = decodeView(model, c); !problem.empty()) return problem;
    return {};
}

} // namespace facet::renderer::detail

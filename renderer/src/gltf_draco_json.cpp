#include "gltf_draco_json.hpp"

#include "gltf_prechecks.hpp"

#include <cstring>
#include <nlohmann/json.hpp>

namespace facet::renderer::detail {

std::optional<std::string> detachDracoIndices(std::string_view json, DetachedIndices& detached) {
    if (json.find("KHR_draco_mesh_compression") == std::string_view::npos) return std::nullopt;
    nlohmann::json document = nlohmann::json::parse(json, nullptr, false);
    if (document.is_discarded() || !document.is_object() || !document.contains("meshes") ||
        !document["meshes"].is_array())
        return std::nullopt;
    nlohmann::json& meshes = document["meshes"];
    for (size_t m = 0; m < meshes.size(); ++m) {
        if (!meshes[m].is_object() || !meshes[m].contains("primitives") ||
            !meshes[m]["primitives"].is_array())
            continue;
        nlohmann::json& primitives = meshes[m]["primitives"];
        for (size_t p = 0; p < primitives.size(); ++p) {
            nlohmann::json& primitive = primitives[p];
            if (!primitive.is_object() || !primitive.contains("indices") ||
                !primitive["indices"].is_number_integer() || !primitive.contains("extensions") ||
                !primitive["extensions"].is_object() ||
                !primitive["extensions"].contains("KHR_draco_mesh_compression"))
                continue;
            detached[{m, p}] = primitive["indices"].get<int>();
            primitive.erase("indices");
        }
    }
    if (detached.empty()) return std::nullopt;
    return document.dump();
}

std::vector<uint8_t> withGlbJson(std::span<const uint8_t> glb, std::string_view json) {
    constexpr size_t kHeader = 12, kChunkHeader = 8;
    auto word = [&](size_t at) {
        uint32_t w;
        std::memcpy(&w, glb.data() + at, 4);
        return w;
    };
    auto put = [](std::vector<uint8_t>& out, uint32_t w) {
        const auto* p = reinterpret_cast<const uint8_t*>(&w);
        out.insert(out.end(), p, p + 4);
    };
    const size_t oldJson = word(12), rest = kHeader + kChunkHeader + oldJson;
    std::string padded(json);
    padded.append((4 - padded.size() % 4) % 4, ' ');
    // Made from the range rather than inserted into an empty vector, which GCC 12 takes for an overflow.
    std::vector<uint8_t> out(glb.begin(), glb.begin() + 8); // magic, version
    put(out, uint32_t(kHeader + kChunkHeader + padded.size() + (glb.size() - rest)));
    put(out, uint32_t(padded.size()));
    put(out, word(16)); // the JSON chunk's type
    out.insert(out.end(), padded.begin(), padded.end());
    out.insert(out.end(), glb.begin() + std::ptrdiff_t(rest), glb.end());
    return out;
}

} // namespace facet::renderer::detail

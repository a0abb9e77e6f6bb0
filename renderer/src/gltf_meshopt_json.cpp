#include "gltf_meshopt_json.hpp"

#include <nlohmann/json.hpp>

namespace facet::renderer::detail {

std::optional<std::string> emptyMeshoptFallbacks(std::string_view json, FallbackBuffers& fallbacks) {
    if (json.find("EXT_meshopt_compression") == std::string_view::npos) return std::nullopt;
    nlohmann::json document = nlohmann::json::parse(json, nullptr, false);
    if (document.is_discarded() || !document.is_object() || !document.contains("buffers") ||
        !document["buffers"].is_array())
        return std::nullopt;
    nlohmann::json& buffers = document["buffers"];
    for (size_t b = 0; b < buffers.size(); ++b) {
        nlohmann::json& buffer = buffers[b];
        if (!buffer.is_object() || buffer.contains("uri") || !buffer.contains("byteLength") ||
            !buffer["byteLength"].is_number_unsigned() || !buffer.contains("extensions") ||
            !buffer["extensions"].is_object() || !buffer["extensions"].contains("EXT_meshopt_compression"))
            continue;
        const nlohmann::json& extension = buffer["extensions"]["EXT_meshopt_compression"];
        if (!extension.is_object() || !extension.contains("fallback") || extension["fallback"] != true)
            continue;
        fallbacks[b] = buffer["byteLength"].get<uint64_t>();
        // One zero byte: tinygltf refuses an empty data URI.
        buffer["uri"] = "data:application/octet-stream;base64,AA==";
        buffer["byteLength"] = 1;
    }
    if (fallbacks.empty()) return std::nullopt;
    return document.dump();
}

} // namespace facet::renderer::detail

#include "gltf_prechecks.hpp"

#include <cstring>

namespace facet::renderer::detail {
namespace {

constexpr uint32_t kMagic = 0x46546C67;     // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A; // "JSON"
constexpr size_t kHeader = 12, kChunkHeader = 8;

uint32_t word(std::span<const uint8_t> file, size_t at) {
    uint32_t v;
    std::memcpy(&v, file.data() + at, 4); // GLB is little-endian, as is every machine Facet runs on
    return v;
}

} // namespace

std::string glbContainerProblem(std::span<const uint8_t> file) {
    size_t size = file.size();
    if (size < kHeader + kChunkHeader)
        return "is " + std::to_string(size) + " bytes, too short for a GLB header and its JSON chunk";
    if (word(file, 0) != kMagic) return "does not start with the GLB magic 'glTF'";
    if (const uint32_t version = word(file, 4); version != 2)
        return "is GLB version " + std::to_string(version) + "; Facet reads version 2";
    if (const uint32_t length = word(file, 8); length > size)
        return "declares a length of " + std::to_string(length) + " bytes but has " + std::to_string(size);
    // Bytes after the declared length are not part of the GLB (the validator only warns of them).
    file = file.first(word(file, 8));
    size = file.size();
    if (size < kHeader + kChunkHeader)
        return "declares a length of " + std::to_string(size) + " bytes, too short for its JSON chunk";
    const uint64_t jsonLength = word(file, 12);
    if (word(file, 16) != kJsonChunk) return "its first chunk is not the JSON chunk";
    if (jsonLength == 0) return "its JSON chunk is empty";
    if (jsonLength > size - kHeader - kChunkHeader)
        return "its JSON chunk declares " + std::to_string(jsonLength) + " bytes; " +
               std::to_string(size - kHeader - kChunkHeader) + " follow it";
    const uint64_t next = kHeader + kChunkHeader + jsonLength;
    if (next == size) return {};
    if (size - next < kChunkHeader) return "ends inside a chunk header at byte " + std::to_string(next);
    if (const uint64_t binLength = word(file, size_t(next)); binLength > size - next - kChunkHeader)
        return "its second chunk declares " + std::to_string(binLength) + " bytes; " +
               std::to_string(size - next - kChunkHeader) + " follow it";
    return {};
}

size_t glbLength(std::span<const uint8_t> file) {
    return word(file, 8);
}

std::string_view glbJson(std::span<const uint8_t> file) {
    return {reinterpret_cast<const char*>(file.data()) + kHeader + kChunkHeader, word(file, 12)};
}

std::string jsonNestingProblem(std::string_view json) {
    size_t depth = 0;
    bool inString = false, escaped = false;
    for (size_t i = 0; i < json.size(); ++i) {
        const char c = json[i];
        if (inString) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonNesting)
                return "its JSON is nested deeper than " + std::to_string(kMaxJsonNesting) +
                       " levels (at byte " + std::to_string(i) + ")";
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return {};
}

} // namespace facet::renderer::detail

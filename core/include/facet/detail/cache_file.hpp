// The one file format of Facet's on-disk caches (compiled shaders, the Vulkan pipeline cache, OpenGL program
// binaries): an 8-byte magic, the entry's key, a 64-bit checksum of the payload, the payload. Files are
// written under a temporary name and renamed, so a reader never sees half of one, and a file whose magic, key
// or checksum does not match is reported as corrupt rather than handed to anyone.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace facet::detail {

// Two independent 64-bit FNV-1a hashes (different offset bases): a 128-bit key, so that collisions are
// practically impossible; an entry still stores its key to reject a mismatched file.
class ContentHash {
public:
    // Each part ends with a separator, so that ("ab", "c") differs from ("a", "bc").
    void add(std::string_view part);
    std::string hex() const; // 32 hex digits
private:
    uint64_t a_ = 0xcbf29ce484222325ull;
    uint64_t b_ = 0x84222325cbf29ce4ull;
};

using CacheMagic = std::array<char, 8>;

struct CacheEntry {
    enum class Status { Missing, Corrupt, Valid };
    Status status = Status::Missing;
    std::vector<uint8_t> payload;
};

CacheEntry readCacheFile(const std::filesystem::path& path, const CacheMagic& magic, std::string_view key);
// False when the file could not be written (the cache is then only slower, never wrong).
bool writeCacheFile(const std::filesystem::path& path, const CacheMagic& magic, std::string_view key,
                    std::span<const uint8_t> payload);

} // namespace facet::detail

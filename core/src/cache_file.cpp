#include "facet/detail/cache_file.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>
#include <unistd.h>

namespace facet::detail {
namespace {

constexpr uint64_t kFnvPrime = 0x100000001b3ull;

uint64_t checksum(std::span<const uint8_t> bytes) {
    uint64_t h = 0xcbf29ce484222325ull;
    for (uint8_t c : bytes) h = (h ^ c) * kFnvPrime;
    return h;
}

} // namespace

void ContentHash::add(std::string_view part) {
    for (unsigned char c : part) {
        a_ = (a_ ^ c) * kFnvPrime;
        b_ = (b_ ^ c) * kFnvPrime + 0x9e3779b97f4a7c15ull;
    }
    a_ = (a_ ^ 0xff) * kFnvPrime;
    b_ = (b_ ^ 0xff) * kFnvPrime;
}

std::string ContentHash::hex() const {
    char text[33];
    std::snprintf(text, sizeof text, "%016llx%016llx", static_cast<unsigned long long>(a_),
                  static_cast<unsigned long long>(b_));
    return text;
}

CacheEntry readCacheFile(const std::filesystem::path& path, const CacheMagic& magic, std::string_view key) {
    CacheEntry entry;
    std::ifstream in(path, std::ios::binary);
    if (!in) return entry;
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
    const size_t header = magic.size() + key.size() + 8;
    entry.status = CacheEntry::Status::Corrupt;
    if (bytes.size() <= header || !std::equal(magic.begin(), magic.end(), bytes.begin()) ||
        !std::equal(key.begin(), key.end(), bytes.begin() + static_cast<std::ptrdiff_t>(magic.size())))
        return entry;
    uint64_t stored = 0;
    std::memcpy(&stored, bytes.data() + magic.size() + key.size(), 8);
    const std::span<const uint8_t> payload(bytes.data() + header, bytes.size() - header);
    if (checksum(payload) != stored) return entry;
    entry.status = CacheEntry::Status::Valid;
    entry.payload.assign(payload.begin(), payload.end());
    return entry;
}

bool writeCacheFile(const std::filesystem::path& path, const CacheMagic& magic, std::string_view key,
                    std::span<const uint8_t> payload) {
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    const uint64_t sum = checksum(payload);
    const std::filesystem::path temp = path.string() + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(temp, std::ios::binary);
        out.write(magic.data(), static_cast<std::streamsize>(magic.size()));
        out.write(key.data(), static_cast<std::streamsize>(key.size()));
        out.write(reinterpret_cast<const char*>(&sum), 8);
        out.write(reinterpret_cast<const char*>(payload.data()),
                  static_cast<std::streamsize>(payload.size()));
        if (!out) {
            out.close();
            std::filesystem::remove(temp, ec);
            return false;
        }
    }
    std::filesystem::rename(temp, path, ec);
    if (ec) std::filesystem::remove(temp, ec);
    return !ec;
}

} // namespace facet::detail

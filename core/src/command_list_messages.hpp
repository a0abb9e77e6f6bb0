// What the CommandList checks share across their files: quoting names in messages, and the integer clear
// check that render passes and clearTexture both make. Internal to the core.
#pragma once

#include "facet/error.hpp"
#include "facet/resources.hpp"

#include <array>
#include <cmath>
#include <string>
#include <string_view>

namespace facet::detail {

// Appended rather than `"'" + std::string(name)`: GCC 12 warns falsely (-Wrestrict) on that form in release.
inline std::string inQuotes(std::string_view name) {
    std::string quoted(1, '\'');
    quoted.append(name).push_back('\'');
    return quoted;
}

// An integer format is cleared to whole numbers a float holds exactly; anything else would clear to a value
// nobody asked for. The names go into the message only on failure, so that a frame's clears allocate
// nothing; `pass` is null for clearTexture.
inline void requireIntegerClear(const std::array<float, 4>& value, const Texture& texture,
                                const std::string* pass) {
    const Format format = texture.format();
    for (uint32_t c = 0; c < formatInfo(format).channels; ++c) {
        if (value[c] >= 0.0f && value[c] <= float(kMaxIntegerClear) && value[c] == std::floor(value[c]))
            continue;
        const std::string what = pass ? "render pass " + inQuotes(*pass) + ": colour attachment "
                                      : std::string("clearTexture of ");
        fail(ErrorCode::InvalidArgument, what + inQuotes(texture.desc().name) + ": the " +
                                             std::string(toString(format)) + " clear value " +
                                             std::to_string(value[c]) + " is not a whole number from 0 to " +
                                             std::to_string(kMaxIntegerClear));
    }
}

} // namespace facet::detail

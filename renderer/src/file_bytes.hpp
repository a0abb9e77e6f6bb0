// A file's whole content, for the loaders: an Error(Io) naming the file when it cannot be opened or read.
#pragma once

#include "facet/error.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace facet::renderer::detail {

inline std::vector<uint8_t> readFileBytes(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        fail(ErrorCode::Io, file.string() + ": cannot open the file");
    std::ifstream in(file, std::ios::binary);
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) fail(ErrorCode::Io, file.string() + ": cannot read the file");
    return bytes;
}

} // namespace facet::renderer::detail

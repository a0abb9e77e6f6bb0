#include "sample_support.hpp"

#include <charconv>
#include <cmath>

namespace facet::samples {

uint32_t parseCount(const std::string& flag, const std::string& value) {
    uint32_t count = 0;
    const char* end = value.data() + value.size();
    const auto [stop, error] = std::from_chars(value.data(), end, count);
    if (error != std::errc() || stop != end || value.empty())
        fail(ErrorCode::InvalidArgument, flag + " wants a whole number, got '" + value + "'");
    return count;
}

double parseReal(const std::string& flag, const std::string& value) {
    double real = 0;
    const char* end = value.data() + value.size();
    const auto [stop, error] = std::from_chars(value.data(), end, real);
    if (error != std::errc() || stop != end || value.empty() || !std::isfinite(real))
        fail(ErrorCode::InvalidArgument, flag + " wants a number, got '" + value + "'");
    return real;
}

Size parseSize(const std::string& value) {
    const auto x = value.find('x');
    if (x == std::string::npos)
        fail(ErrorCode::InvalidArgument, "--size wants WIDTHxHEIGHT, got '" + value + "'");
    const Size size{parseCount("--size", value.substr(0, x)), parseCount("--size", value.substr(x + 1))};
    if (size.width == 0 || size.height == 0) fail(ErrorCode::InvalidArgument, "--size must be positive");
    return size;
}

} // namespace facet::samples

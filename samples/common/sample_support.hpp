// What the Facet samples share around the RHI: parsing their common flags.
#pragma once

#include "facet/facet.hpp"

#include <cstdint>
#include <string>

namespace facet::samples {

struct Size {
    uint32_t width = 0, height = 0;
};
// A whole number given to `flag`; Error(InvalidArgument) naming the flag otherwise.
uint32_t parseCount(const std::string& flag, const std::string& value);
// A finite number given to `flag`; Error(InvalidArgument) naming the flag otherwise.
double parseReal(const std::string& flag, const std::string& value);
// A --size value, "WIDTHxHEIGHT", both positive; Error(InvalidArgument) otherwise.
Size parseSize(const std::string& value);

} // namespace facet::samples

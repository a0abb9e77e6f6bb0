// Run time against error, per scene, with the Pareto frontier: drawn into a PNG without any plotting library.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace facet::bench {

struct ChartPoint {
    std::string scene, label;
    double milliseconds = 0; // x, log scale
    double error = 0;        // y (RMSE), log scale
};

// One panel per scene; points on the frontier (no other point is both faster and more accurate) are joined.
void writeChart(const std::filesystem::path& path, const std::vector<ChartPoint>& points);

} // namespace facet::bench

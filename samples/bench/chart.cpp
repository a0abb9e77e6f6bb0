#include "chart.hpp"

#include "facet/image.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stb/stb_easy_font.h>

namespace facet::bench {
namespace {

struct Canvas {
    uint32_t width, height;
    ImageRGBA32F image;
    Canvas(uint32_t w, uint32_t h)
        : width(w), height(h), image{w, h, std::vector<std::array<float, 4>>(size_t(w) * h, {1, 1, 1, 1})} {}
    void dot(int x, int y, std::array<float, 4> c) {
        if (x >= 0 && y >= 0 && x < int(width) && y < int(height))
            image.pixels[size_t(y) * width + size_t(x)] = c;
    }
    void line(double x0, double y0, double x1, double y1, std::array<float, 4> c) {
        const int steps = int(std::max(std::fabs(x1 - x0), std::fabs(y1 - y0))) + 1;
        for (int i = 0; i <= steps; ++i)
            dot(int(std::lround(x0 + (x1 - x0) * i / steps)), int(std::lround(y0 + (y1 - y0) * i / steps)),
                c);
    }
    void disc(double cx, double cy, int r, std::array<float, 4> c) {
        for (int y = -r; y <= r; ++y)
            for (int x = -r; x <= r; ++x)
                if (x * x + y * y <= r * r) dot(int(cx) + x, int(cy) + y, c);
    }
    // stb_easy_font gives quads for the text; fill them.
    void text(double x, double y, const std::string& s, std::array<float, 4> c = {0, 0, 0, 1}) {
        std::vector<char> buffer(s.size() * 300 + 64);
        std::string copy = s;
        const int quads =
            stb_easy_font_print(float(x), float(y), copy.data(), nullptr, buffer.data(), int(buffer.size()));
        const auto* v = reinterpret_cast<const float*>(buffer.data());
        for (int q = 0; q < quads; ++q) {
            const float* quad = v + q * 16; // four vertices of x, y, z, colour
            for (int py = int(quad[1]); py < int(quad[9]); ++py)
                for (int px = int(quad[0]); px < int(quad[4]); ++px) dot(px, py, c);
        }
    }
};

struct Box {
    double x0, y0, x1, y1;
    static Box around(double x, double y, double r) { return {x - r, y - r, x + r, y + r}; }
    bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

std::array<float, 4> colourFor(size_t i) {
    static const std::array<float, 4> palette[] = {{0.85f, 0.2f, 0.15f, 1}, {0.15f, 0.45f, 0.85f, 1},
                                                   {0.2f, 0.65f, 0.25f, 1}, {0.8f, 0.55f, 0.1f, 1},
                                                   {0.55f, 0.25f, 0.7f, 1}, {0.1f, 0.6f, 0.6f, 1}};
    return palette[i % 6];
}

} // namespace

void writeChart(const std::filesystem::path& path, const std::vector<ChartPoint>& points) {
    std::map<std::string, std::vector<ChartPoint>> scenes;
    for (const ChartPoint& p : points) scenes[p.scene].push_back(p);
    const uint32_t panelW = 640, panelH = 400;
    Canvas canvas(panelW, panelH * uint32_t(std::max<size_t>(scenes.size(), 1)));
    uint32_t panel = 0;
    for (auto& [scene, list] : scenes) {
        const double top = panel * panelH, left = 70, right = panelW - 20, plotTop = top + 40,
                     bottom = top + panelH - 50;
        double minX = 1e30, maxX = -1e30, minY = 1e30, maxY = -1e30;
        for (const ChartPoint& p : list) {
            minX = std::min(minX, std::log10(std::max(p.milliseconds, 1e-3))),
            maxX = std::max(maxX, std::log10(std::max(p.milliseconds, 1e-3)));
            minY = std::min(minY, std::log10(std::max(p.error, 1e-6))),
            maxY = std::max(maxY, std::log10(std::max(p.error, 1e-6)));
        }
        minX -= 0.1, maxX += 0.1, minY -= 0.1, maxY += 0.1;
        auto px = [&](double ms) {
            return left + (std::log10(std::max(ms, 1e-3)) - minX) / (maxX - minX) * (right - left);
        };
        auto py = [&](double e) {
            return bottom - (std::log10(std::max(e, 1e-6)) - minY) / (maxY - minY) * (bottom - plotTop);
        };
        canvas.line(left, bottom, right, bottom, {0, 0, 0, 1});
        canvas.line(left, plotTop, left, bottom, {0, 0, 0, 1});
        canvas.text(left, top + 12, scene + ": run time (GPU ms, log) against error (RMSE, log)");
        char tick[64];
        std::snprintf(tick, sizeof tick, "%.3g ms", std::pow(10.0, minX + 0.1));
        canvas.text(left, bottom + 8, tick);
        std::snprintf(tick, sizeof tick, "%.3g ms", std::pow(10.0, maxX - 0.1));
        canvas.text(right - 60, bottom + 8, tick);
        std::snprintf(tick, sizeof tick, "%.3g", std::pow(10.0, maxY - 0.1));
        canvas.text(4, plotTop + 4, tick);
        std::snprintf(tick, sizeof tick, "%.3g", std::pow(10.0, minY + 0.1));
        canvas.text(4, bottom - 8, tick);
        // The frontier: sorted by time, keep each point more accurate than every faster one.
        std::vector<ChartPoint> sorted = list;
        std::sort(sorted.begin(), sorted.end(),
                  [](const ChartPoint& a, const ChartPoint& b) { return a.milliseconds < b.milliseconds; });
        std::vector<ChartPoint> frontier;
        for (const ChartPoint& p : sorted)
            if (frontier.empty() || p.error < frontier.back().error) frontier.push_back(p);
        for (size_t i = 1; i < frontier.size(); ++i)
            canvas.line(px(frontier[i - 1].milliseconds), py(frontier[i - 1].error),
                        px(frontier[i].milliseconds), py(frontier[i].error), {0.4f, 0.4f, 0.4f, 1});
        // Points often coincide (a variant that changes nothing measurable): each label takes the nearest
        // free slot beside its point, joined to it by a thin line when it had to move away.
        std::vector<Box> taken;
        for (const ChartPoint& p : sorted) taken.push_back(Box::around(px(p.milliseconds), py(p.error), 5));
        for (size_t i = 0; i < sorted.size(); ++i) {
            const ChartPoint& p = sorted[i];
            const double x = px(p.milliseconds), y = py(p.error);
            canvas.disc(x, y, 4, colourFor(i));
            const double w = stb_easy_font_width(const_cast<char*>(p.label.c_str())), h = 10;
            Box label{x + 7, y - 4, x + 7 + w, y - 4 + h};
            for (int attempt = 0; attempt < 40; ++attempt) {
                const double dy = 12.0 * ((attempt / 2 + 1) / 2) * ((attempt / 2) % 2 ? 1 : -1);
                const double lx = attempt % 2 ? x - 7 - w : x + 7;
                const Box candidate{lx, y - 4 + dy, lx + w, y - 4 + dy + h};
                const bool inside = candidate.x0 > left && candidate.x1 < panelW &&
                                    candidate.y0 >= plotTop - 20 && candidate.y1 < bottom;
                if (inside && std::none_of(taken.begin(), taken.end(),
                                           [&](const Box& b) { return b.overlaps(candidate); })) {
                    label = candidate;
                    break;
                }
            }
            taken.push_back(label);
            if (std::fabs(label.y0 - (y - 4)) > 1)
                canvas.line(x, y, label.x0 < x ? label.x1 : label.x0, (label.y0 + label.y1) / 2,
                            {0.75f, 0.75f, 0.75f, 1});
            canvas.text(label.x0, label.y0, p.label, colourFor(i));
        }
        canvas.text(left, bottom + 24,
                    "grey line: the Pareto frontier (nothing is both faster and more accurate)");
        ++panel;
    }
    writePng(path, canvas.image);
}

} // namespace facet::bench

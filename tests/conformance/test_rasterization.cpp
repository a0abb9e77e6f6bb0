// Coverage, orientation, culling, scissor, viewport and primitive topologies.
#include "conformance_helpers.hpp"

using namespace facet;
using namespace facet::test;

namespace {

constexpr uint32_t kSize = 16;

struct SolidDraw {
    Shader shader;
    GraphicsPipeline pipeline;
    SolidDraw(Context& ctx, Format format, const std::function<void(GraphicsPipelineDesc&)>& tweak = {}) {
        shader = ctx.shader("solid.glsl");
        GraphicsPipelineDesc desc = pipelineDesc(shader, {format}, positions3D());
        if (tweak) tweak(desc);
        pipeline = ctx.device.createGraphicsPipeline(desc);
    }
};

std::vector<Vec3> toNdc(const std::vector<Vec2>& pixels, uint32_t w, uint32_t h) {
    std::vector<Vec3> out;
    for (const Vec2& p : pixels) out.push_back({ndcX(p.x, w), ndcY(p.y, h), 0.0f});
    return out;
}

// Draws `vertices` (NDC) with one colour each batch into a fresh 16x16 RGBA8 target cleared to black.
TextureData drawBatches(Context& ctx, SolidDraw& draw,
                        const std::vector<std::pair<std::vector<Vec3>, Pixel>>& batches,
                        const std::function<void(CommandList&)>& state = {}) {
    Texture target = ctx.renderTarget(Format::RGBA8_UNORM, kSize, kSize);
    std::vector<Buffer> buffers;
    for (const auto& batch : batches)
        buffers.push_back(ctx.vertexBuffer(batch.first.data(), batch.first.size() * sizeof(Vec3)));
    ctx.run([&](CommandList& cmd) {
        cmd.beginRenderPass(colorPass(target, rgba(0, 0, 0, 1)));
        if (state) state(cmd);
        cmd.bindPipeline(draw.pipeline);
        for (size_t i = 0; i < batches.size(); ++i) {
            cmd.bindVertexBuffer(0, buffers[i]);
            cmd.pushConstants(batches[i].second);
            cmd.draw(static_cast<uint32_t>(batches[i].first.size()));
        }
        cmd.endRenderPass();
    });
    return target.read();
}

double edge(Vec2 a, Vec2 b, Vec2 p) {
    return (double(b.x) - a.x) * (double(p.y) - a.y) - (double(b.y) - a.y) * (double(p.x) - a.x);
}

} // namespace

CONFORMANCE_CASE("a triangle covers exactly the pixel centres inside it", "[raster]") {
    SolidDraw draw(ctx, Format::RGBA8_UNORM);
    // Vertices chosen so that no pixel centre lies on an edge.
    const std::vector<Vec2> tri = {{1.3f, 2.1f}, {14.6f, 5.2f}, {5.1f, 14.7f}};
    const TextureData image = drawBatches(ctx, draw, {{toNdc(tri, kSize, kSize), rgba(1, 1, 1)}});
    requireImage(
        image,
        [&](uint32_t x, uint32_t y) {
            const Vec2 p{float(x) + 0.5f, float(y) + 0.5f};
            const double e0 = edge(tri[0], tri[1], p), e1 = edge(tri[1], tri[2], p),
                         e2 = edge(tri[2], tri[0], p);
            const bool inside = (e0 > 0 && e1 > 0 && e2 > 0) || (e0 < 0 && e1 < 0 && e2 < 0);
            return inside ? rgba(1, 1, 1) : rgba(0, 0, 0);
        },
        0.0f);
}

CONFORMANCE_CASE("NDC +y is the top row and texel row 0", "[raster][orientation]") {
    SolidDraw draw(ctx, Format::RGBA8_UNORM);
    const std::vector<Vec3> upperHalf = {{-1, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {1, 1, 0}, {-1, 1, 0}};
    const TextureData image = drawBatches(ctx, draw, {{upperHalf, rgba(1, 0, 0)}});
    requireImage(
        image, [](uint32_t, uint32_t y) { return y < kSize / 2 ? rgba(1, 0, 0) : rgba(0, 0, 0); }, 0.0f);
}

CONFORMANCE_CASE("shared edges through pixel centres are rasterised exactly once", "[raster][tie-break]") {
    SolidDraw draw(ctx, Format::RGBA8_UNORM,
                   [](GraphicsPipelineDesc& d) { d.blend = {BlendState::additive()}; });
    // A diagonal through pixel centres, a vertical and a horizontal edge through pixel centres.
    const std::vector<Vec2> a = {{0, 0}, {16, 16}, {16, 0}};
    const std::vector<Vec2> b = {{0, 0}, {0, 16}, {16, 16}};
    const float c = 8.5f;
    const std::vector<Vec2> left = {{0, 0}, {0, 16}, {c, 16}, {0, 0}, {c, 16}, {c, 0}};
    const std::vector<Vec2> right = {{c, 0}, {c, 16}, {16, 16}, {c, 0}, {16, 16}, {16, 0}};
    const Pixel quarter = rgba(0.25f, 0.25f, 0, 0.25f);
    const TextureData diagonal =
        drawBatches(ctx, draw, {{toNdc(a, kSize, kSize), quarter}, {toNdc(b, kSize, kSize), quarter}});
    const TextureData vertical =
        drawBatches(ctx, draw, {{toNdc(left, kSize, kSize), quarter}, {toNdc(right, kSize, kSize), quarter}});
    // Covered once: 0.25 (64/255 after rounding); twice would read 128, never 0.
    const Pixel once = rgba(64 / 255.0f, 64 / 255.0f, 0, 1);
    requireImage(diagonal, everywhere(once), 0.0f, false);
    requireImage(vertical, everywhere(once), 0.0f, false);
}

CONFORMANCE_CASE("edges through pixel centres: left edges own their pixels, one of top or bottom does",
                 "[raster][tie-break]") {
    SolidDraw draw(ctx, Format::RGBA8_UNORM);
    // A rectangle whose edges pass through the centres of columns 3 and 10 and of rows 4 and 12.
    const std::vector<Vec2> rect = {{3.5f, 4.5f}, {3.5f, 12.5f},  {10.5f, 12.5f},
                                    {3.5f, 4.5f}, {10.5f, 12.5f}, {10.5f, 4.5f}};
    const TextureData image = drawBatches(ctx, draw, {{toNdc(rect, kSize, kSize), rgba(1, 1, 1)}});
    // Left edges own their pixels on every API Facet runs on. Which horizontal edge does is the API's choice
    // in its own window space: Vulkan's y points down (top-left rule: row 4), OpenGL's points up, so in
    // Facet's top-row-first images OpenGL's "top" edge is row 12. Either way exactly one of the two owns its
    // pixels.
    const bool topOwns = pixelAt(image, 5, 4)[0] == 1.0f;
    INFO("the " << (topOwns ? "top" : "bottom") << " edge owns its pixels on "
                << toString(ctx.device.backend()));
    requireImage(
        image,
        [&](uint32_t x, uint32_t y) {
            const bool rows = topOwns ? (y >= 4 && y < 12) : (y > 4 && y <= 12);
            return (x >= 3 && x < 10 && rows) ? rgba(1, 1, 1) : rgba(0, 0, 0);
        },
        0.0f);
}

CONFORMANCE_CASE("counter-clockwise is front facing and culling removes back faces", "[raster][cull]") {
    // Two triangles with no pixel centre on an edge: the left one counter-clockwise in NDC, the right one
    // clockwise.
    const std::vector<Vec2> left = {{1.3f, 2.1f}, {1.2f, 13.7f}, {7.4f, 8.2f}};
    const std::vector<Vec2> right = {{9.3f, 2.1f}, {15.4f, 8.2f}, {9.2f, 13.7f}};
    const std::vector<Vec3> ccw = toNdc(left, kSize, kSize), cw = toNdc(right, kSize, kSize);
    auto signedArea = [](const std::vector<Vec3>& t) {
        return (t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (t[1].y - t[0].y);
    };
    REQUIRE(signedArea(ccw) > 0);
    REQUIRE(signedArea(cw) < 0);
    auto inside = [](const std::vector<Vec2>& t, uint32_t x, uint32_t y) {
        const Vec2 p{float(x) + 0.5f, float(y) + 0.5f};
        const double e0 = edge(t[0], t[1], p), e1 = edge(t[1], t[2], p), e2 = edge(t[2], t[0], p);
        return (e0 > 0 && e1 > 0 && e2 > 0) || (e0 < 0 && e1 < 0 && e2 < 0);
    };
    const Pixel red = rgba(1, 0, 0), green = rgba(0, 1, 0), black = rgba(0, 0, 0);
    auto expect = [&](bool showLeft, bool showRight) {
        return [=](uint32_t x, uint32_t y) {
            if (showLeft && inside(left, x, y)) return red;
            if (showRight && inside(right, x, y)) return green;
            return black;
        };
    };
    const std::vector<std::pair<std::vector<Vec3>, Pixel>> batches = {{ccw, red}, {cw, green}};
    SolidDraw none(ctx, Format::RGBA8_UNORM);
    requireImage(drawBatches(ctx, none, batches), expect(true, true), 0.0f);
    SolidDraw cullBack(ctx, Format::RGBA8_UNORM,
                       [](GraphicsPipelineDesc& d) { d.cullMode = CullMode::Back; });
    requireImage(drawBatches(ctx, cullBack, batches), expect(true, false), 0.0f);
    SolidDraw cullFront(ctx, Format::RGBA8_UNORM,
                        [](GraphicsPipelineDesc& d) { d.cullMode = CullMode::Front; });
    requireImage(drawBatches(ctx, cullFront, batches), expect(false, true), 0.0f);
    SolidDraw clockwiseFront(ctx, Format::RGBA8_UNORM, [](GraphicsPipelineDesc& d) {
        d.cullMode = CullMode::Back;
        d.frontFace = FrontFace::Clockwise;
    });
    requireImage(drawBatches(ctx, clockwiseFront, batches), expect(false, true), 0.0f);
}

CONFORMANCE_CASE("the scissor rectangle limits writes", "[raster][scissor]") {
    SolidDraw draw(ctx, Format::RGBA8_UNORM);
    std::vector<Vec3> quad;
    for (const Vec2& v : kFullscreenQuad) quad.push_back({v.x, v.y, 0});
    const TextureData image = drawBatches(ctx, draw, {{quad, rgba(0, 0, 1)}}, [](CommandList& cmd) {
        cmd.setScissor({2, 3, 5, 4});
    });
    requireImage(
        image,
        [](uint32_t x, uint32_t y) {
            return (x >= 2 && x < 7 && y >= 3 && y < 7) ? rgba(0, 0, 1) : rgba(0, 0, 0);
        },
        0.0f);
}

CONFORMANCE_CASE("the viewport maps NDC onto its rectangle", "[raster][viewport]") {
    SolidDraw draw(ctx, Format::RGBA8_UNORM);
    std::vector<Vec3> quad;
    for (const Vec2& v : kFullscreenQuad) quad.push_back({v.x, v.y, 0});
    // The upper-left quadrant of NDC inside a viewport at (8, 4) of 8x8 lands on its top-left 4x4.
    const std::vector<Vec3> upperLeft = {{-1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, 1, 0}, {-1, 1, 0}};
    const TextureData image = drawBatches(ctx, draw, {{upperLeft, rgba(1, 1, 0)}}, [](CommandList& cmd) {
        cmd.setViewport({8, 4, 8, 8, 0, 1});
    });
    requireImage(
        image,
        [](uint32_t x, uint32_t y) {
            return (x >= 8 && x < 12 && y >= 4 && y < 8) ? rgba(1, 1, 0) : rgba(0, 0, 0);
        },
        0.0f);
}

CONFORMANCE_CASE("points and lines land on their pixels", "[raster][topology]") {
    SolidDraw points(ctx, Format::RGBA8_UNORM,
                     [](GraphicsPipelineDesc& d) { d.topology = PrimitiveTopology::PointList; });
    SolidDraw lines(ctx, Format::RGBA8_UNORM,
                    [](GraphicsPipelineDesc& d) { d.topology = PrimitiveTopology::LineList; });
    const TextureData dots =
        drawBatches(ctx, points, {{toNdc({{2.5f, 3.5f}, {12.5f, 9.5f}}, kSize, kSize), rgba(1, 0, 1)}});
    requireImage(
        dots,
        [](uint32_t x, uint32_t y) {
            return (x == 2 && y == 3) || (x == 12 && y == 9) ? rgba(1, 0, 1) : rgba(0, 0, 0);
        },
        0.0f);
    // A horizontal line along row 6 from the centre of column 1 to that of column 11 (the last pixel
    // excluded).
    const TextureData line =
        drawBatches(ctx, lines, {{toNdc({{1.5f, 6.5f}, {11.5f, 6.5f}}, kSize, kSize), rgba(0, 1, 1)}});
    requireImage(
        line,
        [](uint32_t x, uint32_t y) { return y == 6 && x >= 1 && x < 11 ? rgba(0, 1, 1) : rgba(0, 0, 0); },
        0.0f);
}

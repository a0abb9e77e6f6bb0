// Small building blocks the conformance cases share.
#pragma once

#include "facet/facet.hpp"
#include "image_compare.hpp"
#include "test_context.hpp"

#include <catch2/catch.hpp>
#include <vector>

namespace facet::test {

struct Vec2 {
    float x, y;
};
struct Vec3 {
    float x, y, z;
};
struct Vec4 {
    float x, y, z, w;
};

// Two counter-clockwise triangles covering all of NDC.
inline constexpr Vec2 kFullscreenQuad[6] = {{-1, -1}, {1, -1}, {1, 1}, {-1, -1}, {1, 1}, {-1, 1}};

inline VertexLayout positions2D() {
    return {{{sizeof(Vec2), false}}, {{0, 0, VertexFormat::Float2, 0}}};
}
inline VertexLayout positions3D() {
    return {{{sizeof(Vec3), false}}, {{0, 0, VertexFormat::Float3, 0}}};
}

inline GraphicsPipelineDesc pipelineDesc(const Shader& shader, std::vector<Format> colors,
                                         VertexLayout layout, const std::string& name = "test pipeline") {
    GraphicsPipelineDesc desc;
    desc.shader = &shader;
    desc.colorFormats = std::move(colors);
    desc.vertexLayout = std::move(layout);
    desc.name = name;
    return desc;
}

inline RenderPassDesc colorPass(Texture& target, Pixel clear = {0, 0, 0, 0}) {
    RenderPassDesc pass;
    pass.colors.push_back({.texture = &target, .clearColor = clear});
    pass.label = "test pass";
    return pass;
}

// Axis-aligned rectangle in pixel coordinates (row 0 at the top) as two CCW triangles in NDC.
inline std::vector<Vec2> pixelRect(float x0, float y0, float x1, float y1, uint32_t width, uint32_t height) {
    const Vec2 a{ndcX(x0, width), ndcY(y1, height)}, b{ndcX(x1, width), ndcY(y1, height)};
    const Vec2 c{ndcX(x1, width), ndcY(y0, height)}, d{ndcX(x0, width), ndcY(y0, height)};
    return {a, b, c, a, c, d};
}

inline Pixel rgba(float r, float g, float b, float a = 1.0f) {
    return {r, g, b, a};
}
inline ExpectedPixel everywhere(Pixel p) {
    return [p](uint32_t, uint32_t) { return p; };
}

// The error code and a fragment of the message a call must throw.
#define REQUIRE_FACET_ERROR(expression, errorCode, fragment)                                                 \
    do {                                                                                                     \
        bool thrown_ = false;                                                                                \
        try {                                                                                                \
            expression;                                                                                      \
        } catch (const ::facet::Error& e_) {                                                                 \
            thrown_ = true;                                                                                  \
            INFO("message: " << e_.what());                                                                  \
            CHECK(e_.code() == (errorCode));                                                                 \
            CHECK_THAT(std::string(e_.what()), Catch::Matchers::Contains(fragment));                         \
        }                                                                                                    \
        REQUIRE(thrown_);                                                                                    \
    } while (false)

} // namespace facet::test

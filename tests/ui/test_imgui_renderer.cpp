// Dear ImGui through Facet (ui/src/imgui_renderer.cpp): one known UI drawn on OpenGL and on Vulkan, each
// compared with a CPU rasterisation of the same draw data (the font atlas, a user texture, ImGui's clip
// rectangles, alpha blending), and the two backends with each other.
#include "facet/facet.hpp"
#include "facet/ui/imgui_renderer.hpp"
#include "test_context.hpp"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <imgui.h>
#include <vector>

using namespace facet;

namespace {

constexpr uint32_t kWidth = 320, kHeight = 200;
constexpr std::array<uint8_t, 4> kClear{30, 60, 90, 255};
// A user texture, 4 x 4 texels: red, green, blue and white quadrants of 2 x 2.
constexpr uint32_t kUserSize = 4;

std::vector<uint8_t> userTexels() {
    std::vector<uint8_t> texels;
    for (uint32_t y = 0; y < kUserSize; ++y)
        for (uint32_t x = 0; x < kUserSize; ++x) {
            const uint32_t quadrant = (y / 2) * 2 + x / 2;
            const std::array<uint8_t, 4> colors[] = {
                {255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 255, 255}};
            texels.insert(texels.end(), colors[quadrant].begin(), colors[quadrant].end());
        }
    return texels;
}

// A clip rectangle ImGui does not apply on the CPU: a filled rectangle three times its size, clipped by the
// scissor alone.
const ImVec2 kClipMin{200, 150}, kClipMax{240, 170};

// Where the last frame put the user image: its white quadrant is left out of the count of text pixels.
ImVec2 userImageMin, userImageMax;

// Builds the same frame every time: a window with text, a button, a slider, a checkbox, a user image and a
// scrolled child, plus a clipped rectangle on the foreground list.
void buildFrame(void* userTexture) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(kWidth), float(kHeight));
    io.DeltaTime = 1.0f / 60.0f;
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(8, 8));
    ImGui::SetNextWindowSize(ImVec2(180, 184));
    ImGui::Begin("Facet panel");
    ImGui::Text("backend, frame time");
    ImGui::Button("Frame the model");
    static float exposure = 1.5f;
    ImGui::SliderFloat("exposure", &exposure, 0.0f, 4.0f);
    static bool shadows = true;
    ImGui::Checkbox("shadows", &shadows);
    ImGui::Image(userTexture, ImVec2(32, 32));
    userImageMin = ImGui::GetItemRectMin();
    userImageMax = ImGui::GetItemRectMax();
    ImGui::BeginChild("list", ImVec2(0, 40), true);
    for (int i = 0; i < 12; ++i) ImGui::Text("material %d", i);
    ImGui::EndChild();
    ImGui::End();
    ImDrawList* foreground = ImGui::GetForegroundDrawList();
    foreground->PushClipRect(kClipMin, kClipMax);
    foreground->AddRectFilled(ImVec2(180, 130), ImVec2(300, 190), IM_COL32(255, 0, 0, 255));
    foreground->PopClipRect();
    ImGui::Render();
}

struct Rgba {
    float r, g, b, a;
};

Rgba sample(const uint8_t* texels, uint32_t width, uint32_t height, float u, float v) {
    // Bilinear, clamped to the edge, texel centres at half-integers: as the GPU samples.
    const float x = u * float(width) - 0.5f, y = v * float(height) - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    const float tx = x - fx, ty = y - fy;
    auto texel = [&](int px, int py) {
        px = std::clamp(px, 0, int(width) - 1);
        py = std::clamp(py, 0, int(height) - 1);
        const uint8_t* t = texels + 4 * (size_t(py) * width + size_t(px));
        return Rgba{t[0] / 255.0f, t[1] / 255.0f, t[2] / 255.0f, t[3] / 255.0f};
    };
    const Rgba a = texel(int(fx), int(fy)), b = texel(int(fx) + 1, int(fy)), c = texel(int(fx), int(fy) + 1),
               d = texel(int(fx) + 1, int(fy) + 1);
    auto mix = [](float p, float q, float t) { return p + (q - p) * t; };
    return {mix(mix(a.r, b.r, tx), mix(c.r, d.r, tx), ty), mix(mix(a.g, b.g, tx), mix(c.g, d.g, tx), ty),
            mix(mix(a.b, b.b, tx), mix(c.b, d.b, tx), ty), mix(mix(a.a, b.a, tx), mix(c.a, d.a, tx), ty)};
}

float decode(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}
float encode(float c) {
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1 / 2.4f) - 0.055f;
}
float srgbDecoded(uint8_t encoded) {
    return decode(encoded / 255.0f);
}

// ImGui's draw data rasterised on the CPU at pixel centres, with the scissors and the pipeline's blending:
// of the colours as they are (a UNORM target), or, for an sRGB target (`linear`), of the colours decoded as
// imgui.glsl's LINEAR_TARGET variant decodes them, blended in linear light and encoded on writing. Returns
// the target's values in 0-1.
std::vector<float> rasterise(const ImDrawData& data, const std::vector<uint8_t>& user, void* userId,
                             bool linear) {
    std::vector<float> image(size_t(kWidth) * kHeight * 4);
    for (size_t i = 0; i < image.size(); ++i)
        image[i] = linear && i % 4 != 3 ? srgbDecoded(kClear[i % 4]) : kClear[i % 4] / 255.0f;
    unsigned char* font = nullptr;
    int fontWidth = 0, fontHeight = 0;
    ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&font, &fontWidth, &fontHeight);
    for (int n = 0; n < data.CmdListsCount; ++n) {
        const ImDrawList& list = *data.CmdLists[n];
        for (const ImDrawCmd& command : list.CmdBuffer) {
            const bool isUser = command.TextureId == userId;
            const uint8_t* texels = isUser ? user.data() : font;
            const uint32_t tw = isUser ? kUserSize : uint32_t(fontWidth),
                           th = isUser ? kUserSize : uint32_t(fontHeight);
            for (uint32_t e = 0; e < command.ElemCount; e += 3) {
                const ImDrawVert* v[3];
                for (int k = 0; k < 3; ++k)
                    v[k] = &list.VtxBuffer[int(command.VtxOffset +
                                               list.IdxBuffer[int(command.IdxOffset + e) + k])];
                const float area = (v[1]->pos.x - v[0]->pos.x) * (v[2]->pos.y - v[0]->pos.y) -
                                   (v[2]->pos.x - v[0]->pos.x) * (v[1]->pos.y - v[0]->pos.y);
                if (area == 0) continue;
                // The triangle's pixel bounds inside the clip rectangle and the target.
                const float left =
                    std::max({std::min({v[0]->pos.x, v[1]->pos.x, v[2]->pos.x}), command.ClipRect.x, 0.0f});
                const float right = std::min(
                    {std::max({v[0]->pos.x, v[1]->pos.x, v[2]->pos.x}), command.ClipRect.z, float(kWidth)});
                const float top =
                    std::max({std::min({v[0]->pos.y, v[1]->pos.y, v[2]->pos.y}), command.ClipRect.y, 0.0f});
                const float bottom = std::min(
                    {std::max({v[0]->pos.y, v[1]->pos.y, v[2]->pos.y}), command.ClipRect.w, float(kHeight)});
                const int x0 = int(std::floor(left)), x1 = int(std::ceil(right));
                const int y0 = int(std::floor(top)), y1 = int(std::ceil(bottom));
                for (int y = y0; y < y1; ++y)
                    for (int x = x0; x < x1; ++x) {
                        const float px = float(x) + 0.5f, py = float(y) + 0.5f;
                        if (px < command.ClipRect.x || px >= command.ClipRect.z || py < command.ClipRect.y ||
                            py >= command.ClipRect.w)
                            continue;
                        float w[3];
                        for (int k = 0; k < 3; ++k) {
                            const ImDrawVert* a = v[(k + 1) % 3];
                            const ImDrawVert* b = v[(k + 2) % 3];
                            w[k] = ((b->pos.x - a->pos.x) * (py - a->pos.y) -
                                    (b->pos.y - a->pos.y) * (px - a->pos.x)) /
                                   area;
                        }
                        if (w[0] < 0 || w[1] < 0 || w[2] < 0) continue;
                        float u = 0, t = 0, color[4] = {0, 0, 0, 0};
                        for (int k = 0; k < 3; ++k) {
                            u += w[k] * v[k]->uv.x;
                            t += w[k] * v[k]->uv.y;
                            for (int c = 0; c < 4; ++c)
                                color[c] += w[k] * float((v[k]->col >> (8 * c)) & 0xff) / 255.0f;
                        }
                        const Rgba s = sample(texels, tw, th, u, t);
                        float src[4] = {color[0] * s.r, color[1] * s.g, color[2] * s.b, color[3] * s.a};
                        if (linear)
                            for (int c = 0; c < 3; ++c) src[c] = decode(src[c]);
                        float* dst = &image[4 * (size_t(y) * kWidth + size_t(x))];
                        for (int c = 0; c < 3; ++c) dst[c] = src[c] * src[3] + dst[c] * (1 - src[3]);
                        dst[3] = src[3] + dst[3] * (1 - src[3]);
                    }
            }
        }
    }
    if (linear)
        for (size_t i = 0; i < image.size(); ++i)
            if (i % 4 != 3) image[i] = encode(image[i]);
    return image;
}

struct Drawn {
    TextureData image, srgbImage;
    ui::ImGuiRenderer::Stats stats;
    std::vector<float> reference, srgbReference;
};

Drawn drawOn(Backend backend) {
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsDark();
    Drawn drawn;
    {
        DeviceDesc desc = test::testDeviceDesc();
        desc.backend = backend;
        Device device = Device::create(desc);
        Texture target = device.createTexture(
            {.format = Format::RGBA8_UNORM,
             .width = kWidth,
             .height = kHeight,
             .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc | TextureUsage::TransferDst,
             .name = "ui target"});
        const std::vector<uint8_t> texels = userTexels();
        Texture user = device.createTexture({.width = kUserSize, .height = kUserSize, .name = "user image"});
        user.upload(texels.data(), texels.size());
        {
            ui::ImGuiRenderer renderer(device, FACET_SHADER_SOURCE_DIR);
            // The first frames settle the layout (ImGui sizes items from the previous frame).
            for (int frame = 0; frame < 3; ++frame) buildFrame(ui::ImGuiRenderer::textureId(user));
            CommandList commands = device.createCommandList("ui");
            commands.clearTexture(target, {kClear[0] / 255.0f, kClear[1] / 255.0f, kClear[2] / 255.0f, 1});
            renderer.render(commands, target, *ImGui::GetDrawData());
            device.submit(commands);
            drawn.image = target.read();
            drawn.stats = renderer.stats();
            // The same frame into an sRGB target, through the LINEAR_TARGET variant: it looks the same.
            Texture srgb = device.createTexture(
                {.format = Format::RGBA8_SRGB,
                 .width = kWidth,
                 .height = kHeight,
                 .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc | TextureUsage::TransferDst,
                 .name = "ui sRGB target"});
            CommandList again = device.createCommandList("ui, sRGB");
            again.clearTexture(srgb,
                               {srgbDecoded(kClear[0]), srgbDecoded(kClear[1]), srgbDecoded(kClear[2]), 1});
            renderer.render(again, srgb, *ImGui::GetDrawData());
            device.submit(again);
            drawn.srgbImage = srgb.read();
            drawn.reference =
                rasterise(*ImGui::GetDrawData(), texels, ui::ImGuiRenderer::textureId(user), false);
            drawn.srgbReference =
                rasterise(*ImGui::GetDrawData(), texels, ui::ImGuiRenderer::textureId(user), true);
        }
        CHECK(device.stats().validationErrors == 0);
        CHECK(device.stats().validationWarnings == 0);
    }
    ImGui::DestroyContext();
    return drawn;
}

const uint8_t* pixel(const TextureData& image, uint32_t x, uint32_t y) {
    return reinterpret_cast<const uint8_t*>(image.bytes.data()) + 4 * (size_t(y) * image.width + x);
}

// How far a GPU picture is from its CPU rasterisation: pixels on a triangle's edge may differ (coverage
// rules, fringe alpha), the rest may not.
struct Agreement {
    size_t differing = 0; // pixels with a channel more than 8/255 away
    double psnr = 0;
    size_t whitePixels = 0; // outside the user image: the text's
};

Agreement agreement(const TextureData& image, const std::vector<float>& reference) {
    Agreement a;
    double squared = 0;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            const uint8_t* p = pixel(image, x, y);
            int worst = 0;
            for (int c = 0; c < 3; ++c) {
                const int expected =
                    int(std::lround(reference[4 * (size_t(y) * kWidth + x) + size_t(c)] * 255));
                worst = std::max(worst, std::abs(int(p[c]) - expected));
                squared += double(p[c] - expected) * double(p[c] - expected);
            }
            a.differing += worst > 8;
            const bool inImage = float(x) >= userImageMin.x && float(x) < userImageMax.x &&
                                 float(y) >= userImageMin.y && float(y) < userImageMax.y;
            a.whitePixels += !inImage && p[0] > 200 && p[1] > 200 && p[2] > 200;
        }
    a.psnr = 10 * std::log10(255.0 * 255.0 / (squared / (3.0 * kWidth * kHeight)));
    return a;
}

} // namespace

TEST_CASE("ImGui draws alike on OpenGL, on Vulkan and on the CPU, into UNORM and sRGB targets", "[ui]") {
    const Drawn gl = drawOn(Backend::OpenGL);
    const Drawn vk = drawOn(Backend::Vulkan);
    for (const Drawn* drawn : {&gl, &vk}) {
        REQUIRE(drawn->image.width == kWidth);
        CHECK(drawn->stats.drawCalls >= 3); // the window, the child, the user image and the clipped rectangle
        CHECK(drawn->stats.vertices > 300);
        for (const TextureData* image : {&drawn->image, &drawn->srgbImage}) {
            // The scissor alone clips the foreground rectangle: red inside the clip rectangle, not outside.
            const uint8_t* inside = pixel(*image, 220, 160);
            const uint8_t* outside = pixel(*image, 190, 140);
            CHECK((inside[0] == 255 && inside[1] == 0 && inside[2] == 0));
            CHECK(!(outside[0] == 255 && outside[1] == 0 && outside[2] == 0));
            const bool srgb = image == &drawn->srgbImage;
            const Agreement a = agreement(*image, srgb ? drawn->srgbReference : drawn->reference);
            std::printf(
                "ImGui into %s: %zu of %u pixels more than 8/255 from the CPU, PSNR %.1f dB, %zu white "
                "pixels, %u draws\n",
                srgb ? "RGBA8_SRGB" : "RGBA8_UNORM", a.differing, kWidth * kHeight, a.psnr, a.whitePixels,
                drawn->stats.drawCalls);
            CHECK(a.differing < kWidth * kHeight / 200);
            CHECK(a.psnr > 35);
            CHECK(a.whitePixels > 200); // the text is there
        }
    }
    size_t apart = 0;
    for (size_t i = 0; i < gl.image.bytes.size(); ++i)
        apart +=
            std::abs(std::to_integer<int>(gl.image.bytes[i]) - std::to_integer<int>(vk.image.bytes[i])) > 2;
    CHECK(apart < gl.image.bytes.size() / 1000);
}

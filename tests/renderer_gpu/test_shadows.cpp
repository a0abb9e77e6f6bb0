// Shadow maps on both backends, judged by the CPU reference's shadow rays: where the reference says a pixel
// is in shadow, the GPU must say so too, and where it says lit, lit. Acne (a lit surface shadowing itself)
// and peter-panning (a shadow that leaves its caster) both show as disagreement.
#include "facet/facet.hpp"
#include "facet/renderer/reference_renderer.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "image_compare.hpp"
#include "scene_rendering.hpp"
#include "test_context.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <utility>

using namespace facet;
using namespace facet::renderer;

namespace {

constexpr uint32_t kWidth = 160, kHeight = 120;

View shadowView() {
    View v;
    v.position = {0.6f, 2.4f, 3.2f};
    v.view = glm::lookAt(v.position, glm::vec3(0.3f, 0.2f, 0.3f), glm::vec3(0, 1, 0));
    v.projection = glm::perspectiveRH_ZO(0.9f, float(kWidth) / float(kHeight), 0.5f, 20.0f);
    return v;
}

// Direct light only, so that a shadow takes away all of a pixel's light from that light.
RenderSettings directOnly(bool shadows) {
    RenderSettings s;
    s.msaa = 1;
    s.ambient = glm::vec3(0.0f);
    s.defaultLight = false;
    s.clearColor = glm::vec3(0.0f);
    s.hdrFormat = Format::RGBA32_FLOAT;
    s.shadows = shadows;
    return s;
}

ReferenceSettings referenceDirectOnly(bool shadows) {
    ReferenceSettings r;
    r.width = kWidth;
    r.height = kHeight;
    r.samplesPerPixel = 4;
    r.ambient = glm::dvec3(0.0);
    r.defaultLight = false;
    r.background = glm::dvec3(0.0);
    r.shadows = shadows;
    return r;
}

Light sunLight() {
    Light l;
    l.type = Light::Type::Directional;
    l.intensity = 3.0f;
    return l;
}

Light pointLight() {
    Light l;
    l.type = Light::Type::Point;
    l.intensity = 25.0f;
    return l;
}

float luminance(const std::array<float, 4>& p) {
    return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
}

struct ShadowAgreement {
    size_t lit = 0;         // pixels the light reaches when nothing casts
    size_t shadowed = 0;    // of those, in the reference's shadow
    size_t disagreeing = 0; // classified otherwise by the GPU
};

// A pixel is in shadow where shadows take away more than half of what the light gives it unshadowed.
ShadowAgreement agreement(const ImageRGBA32F& gpuOn, const ImageRGBA32F& gpuOff, const ImageRGBA32F& refOn,
                          const ImageRGBA32F& refOff) {
    ShadowAgreement a;
    for (size_t i = 0; i < gpuOn.pixels.size(); ++i) {
        const float unshadowedGpu = luminance(gpuOff.pixels[i]), unshadowedRef = luminance(refOff.pixels[i]);
        if (unshadowedGpu < 1e-3f || unshadowedRef < 1e-3f) continue;
        ++a.lit;
        const bool refShadow = luminance(refOn.pixels[i]) < 0.5f * unshadowedRef;
        const bool gpuShadow = luminance(gpuOn.pixels[i]) < 0.5f * unshadowedGpu;
        a.shadowed += refShadow;
        a.disagreeing += refShadow != gpuShadow;
    }
    return a;
}

} // namespace

TEST_CASE("shadows of a sun, a spot and a point light fall where the reference's shadow rays say, on both "
          "backends",
          "[renderer-gpu][shadows]") {
    struct Case {
        const char* name;
        Light light;
        glm::vec3 position, direction;
    };
    const Light sun = sunLight(), point = pointLight();
    Light spot;
    spot.type = Light::Type::Spot;
    spot.intensity = 40.0f;
    spot.innerConeAngle = 0.5f;
    spot.outerConeAngle = 0.7f;
    // Each from behind the spheres, so that their shadows fall toward the camera.
    const Case cases[] = {{"sun", sun, glm::vec3(0.0f), glm::vec3(0.4f, -1.0f, 0.6f)},
                          {"spot", spot, glm::vec3(-1.2f, 3.0f, -1.8f), glm::vec3(1.2f, -3.0f, 1.8f)},
                          {"point", point, glm::vec3(-0.6f, 2.4f, -1.4f), glm::vec3(0, -1, 0)}};
    const View view = shadowView();
    for (const Case& c : cases) {
        INFO(c.name);
        Scene scene = test::floorAndSpheres();
        test::addLight(scene, c.light, c.position, c.direction);
        const ImageRGBA32F refOn = renderReference(scene, view, referenceDirectOnly(true));
        const ImageRGBA32F refOff = renderReference(scene, view, referenceDirectOnly(false));
        for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
            INFO(toString(backend));
            const test::RenderedScene on =
                test::renderScene(backend, scene, view, directOnly(true), kWidth, kHeight);
            const test::RenderedScene off =
                test::renderScene(backend, scene, view, directOnly(false), kWidth, kHeight);
            CHECK(on.stats.validationErrors + on.stats.validationWarnings == 0);
            const ShadowAgreement a = agreement(toRGBA32F(on.hdr), toRGBA32F(off.hdr), refOn, refOff);
            const std::filesystem::path out =
                std::filesystem::path(std::getenv("FACET_TEST_OUTPUT")) / "shadows";
            writePng(out / (std::string(c.name) + "-" + toString(backend) + ".png"),
                     toneMap(toRGBA32F(on.hdr), ToneMapper::KhronosNeutral, 1.0f));
            if (backend == Backend::OpenGL)
                writePng(out / (std::string(c.name) + "-reference.png"),
                         toneMap(refOn, ToneMapper::KhronosNeutral, 1.0f));
            const double disagreeing = double(a.disagreeing) / double(a.lit);
            std::printf(
                "%s, %s: %zu lit pixels, %zu in the reference's shadow, %.2f%% classified otherwise\n",
                c.name, toString(backend), a.lit, a.shadowed, 100.0 * disagreeing);
            // The scene is built so that a shadow is a sizeable share of the picture: without shadows the
            // disagreement would be that share.
            REQUIRE(double(a.shadowed) > 0.04 * double(a.lit));
            // What remains is the penumbra of the filter and the map's texels along shadow edges (measured
            // 0.3-0.4% on Mesa).
            CHECK(disagreeing < 0.01);
            CHECK(test::nonFiniteCount(on.hdr) == 0);
            if (std::string(c.name) == "sun") {
                // The measure sees acne: without bias or normal offset the lit floor shadows itself.
                RenderSettings unbiased = directOnly(true);
                unbiased.shadow.depthBiasConstant = unbiased.shadow.depthBiasSlope = 0.0f;
                unbiased.shadow.normalOffset = 0.0f;
                const test::RenderedScene acne =
                    test::renderScene(backend, scene, view, unbiased, kWidth, kHeight);
                const ShadowAgreement b = agreement(toRGBA32F(acne.hdr), toRGBA32F(off.hdr), refOn, refOff);
                writePng(out / (std::string("sun-unbiased-") + toString(backend) + ".png"),
                         toneMap(toRGBA32F(acne.hdr), ToneMapper::KhronosNeutral, 1.0f));
                std::printf("sun, %s, unbiased: %.2f%% classified otherwise\n", toString(backend),
                            100.0 * double(b.disagreeing) / double(b.lit));
                CHECK(double(b.disagreeing) > 0.02 * double(b.lit));
            }
        }
    }
}

TEST_CASE(
    "shadow-map layers are kept while their light, the casters and the bias stand still, and drawn again "
    "when any changes",
    "[renderer-gpu][shadows][skip]") {
    Scene scene = test::floorAndSpheres();
    test::addLight(scene, sunLight(), glm::vec3(0.0f), glm::vec3(0.4f, -1.0f, 0.6f));
    test::addLight(scene, pointLight(), glm::vec3(-0.6f, 2.4f, -1.4f), glm::vec3(0, -1, 0));
    View moved = shadowView();
    moved.position += glm::vec3(0.4f, 0.0f, 0.0f);
    moved.view = glm::lookAt(moved.position, glm::vec3(0.3f, 0.2f, 0.3f), glm::vec3(0, 1, 0));
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(backend));
        DeviceDesc desc = test::testDeviceDesc();
        desc.backend = backend;
        Device device = Device::create(desc);
        Texture output =
            device.createTexture({.format = Format::RGBA8_SRGB,
                                  .width = kWidth,
                                  .height = kHeight,
                                  .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc,
                                  .name = "output"});
        auto frame = [&](SceneRenderer& renderer, const View& view, const RenderSettings& settings) {
            CommandList commands = device.createCommandList("frame");
            const FrameStats stats = renderer.render(commands, output, view, settings);
            device.submit(commands);
            device.waitIdle();
            return std::pair(stats, output.read());
        };
        const std::filesystem::path shaders = std::filesystem::path(FACET_SOURCE_DIR) / "shaders";
        SceneRenderer renderer(device, shaders);
        renderer.setScene(scene);
        const RenderSettings settings = directOnly(true);
        const auto [first, firstImage] = frame(renderer, shadowView(), settings);
        const auto [still, stillImage] = frame(renderer, shadowView(), settings);
        const auto [turned, turnedImage] = frame(renderer, moved, settings);
        std::printf("%s: layers kept of %u: still %u, camera moved %u (draws %u, %u, %u)\n",
                    toString(backend), first.shadowLayers, still.shadowLayersKept, turned.shadowLayersKept,
                    first.shadowDraws, still.shadowDraws, turned.shadowDraws);
        // Three cascades and six point-light faces; nothing kept on the first frame.
        CHECK(first.shadowLayers == 9);
        CHECK(first.shadowLayersKept == 0);
        CHECK(first.shadowDraws > 0);
        // The same view: every layer kept, no depth pass, the same picture.
        CHECK(still.shadowLayersKept == 9);
        CHECK(still.shadowDraws == 0);
        CHECK(test::psnr(firstImage, stillImage) == std::numeric_limits<double>::infinity());
        // A moved camera refits the cascades; the point light's faces do not depend on it. The picture is the
        // one a renderer that keeps nothing draws.
        CHECK(turned.shadowLayersKept == 6);
        SceneRenderer fresh(device, shaders);
        fresh.setScene(scene);
        const auto [freshStats, freshImage] = frame(fresh, moved, settings);
        CHECK(freshStats.shadowLayersKept == 0);
        CHECK(test::psnr(turnedImage, freshImage) == std::numeric_limits<double>::infinity());
        // Another bias, or the scene handed over again, draws every layer.
        RenderSettings biased = settings;
        biased.shadow.depthBiasConstant += 1.0f;
        CHECK(frame(renderer, moved, biased).first.shadowLayersKept == 0);
        renderer.setScene(scene);
        CHECK(frame(renderer, moved, biased).first.shadowLayersKept == 0);
        CHECK(frame(renderer, moved, biased).first.shadowLayersKept == 9);
        // Asked not to keep any, it keeps none.
        biased.shadow.keepUnchangedLayers = false;
        CHECK(frame(renderer, moved, biased).first.shadowLayersKept == 0);
    }
}

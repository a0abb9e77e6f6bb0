// The renderer on both backends, on scenes whose output is known exactly.
#include "facet/facet.hpp"
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/reference_renderer.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "image_compare.hpp"
#include "scene_rendering.hpp"
#include "test_context.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

using namespace facet;
using namespace facet::renderer;
using facet::test::Pixel;

namespace {

// One quad filling an orthographic view, with the given material.
Scene quadScene(const Material& material) {
    Scene s;
    s.materials.push_back(material);
    Primitive quad;
    quad.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    quad.normals.assign(4, {0, 0, 1});
    quad.uv0 = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    quad.material = 0;
    for (const glm::vec3& p : quad.positions) quad.bounds.add(p);
    s.meshes.push_back({"quad", {quad}});
    Node n;
    n.mesh = 0;
    s.nodes.push_back(n);
    s.roots.push_back(0);
    s.touch();
    return s;
}

View orthographic() {
    View v;
    v.position = {0, 0, 2};
    v.view = glm::lookAt(v.position, glm::vec3(0), glm::vec3(0, 1, 0));
    v.projection = glm::orthoRH_ZO(-1.0f, 1.0f, -1.0f, 1.0f, 0.1f, 10.0f);
    return v;
}

// The quad under a sun of `lux` shining down its -Z onto it, the light's node turned `turnDegrees` about Y.
Scene sunlitQuad(const Material& material, float turnDegrees = 0.0f, float lux = 1.0f) {
    Scene scene = quadScene(material);
    Light sun;
    sun.intensity = lux;
    scene.lights.push_back(sun);
    Node light;
    light.light = 0;
    light.rotation = glm::angleAxis(glm::radians(turnDegrees), glm::vec3(0, 1, 0));
    scene.nodes.push_back(light);
    scene.roots.push_back(1);
    scene.touch();
    return scene;
}

// Linear output, no ambient light, single-sampled: each pixel the BRDF's value at its centre.
RenderSettings bareSettings() {
    RenderSettings settings;
    settings.toneMapper = ToneMapper::None;
    settings.ambient = glm::vec3(0.0f);
    settings.msaa = 1;
    return settings;
}

TextureData render(Backend backend, const Scene& scene, const RenderSettings& settings, DeviceStats& stats) {
    const test::RenderedScene rendered = test::renderScene(backend, scene, orthographic(), settings, 16, 16);
    stats = rendered.stats;
    return rendered.output;
}

// `scene` on both backends, every pixel within 1/255 of `expected`, without a validation message or a leak.
void requireOnBothBackends(const Scene& scene, const RenderSettings& settings,
                           const test::ExpectedPixel& expected) {
    for (Backend b : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(b));
        DeviceStats stats;
        const TextureData image = render(b, scene, settings, stats);
        test::requireImage(image, expected, 1.0f / 255 + 1e-4f);
        CHECK(stats.validationErrors + stats.validationWarnings == 0);
        CHECK(stats.totalLiveObjects() == 0);
    }
}

float srgb(float v) {
    return v <= 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

// A rough white-lit dielectric: roughness 1, metallic 0, an orange base colour.
Material lambertianPlaneMaterial() {
    Material m;
    m.baseColorFactor = {0.8f, 0.5f, 0.2f, 1.0f};
    m.metallicFactor = 0.0f;
    m.roughnessFactor = 1.0f;
    return m;
}

// lambertianPlaneMaterial under a 1 lux sun straight down -Z onto a plane facing +Z, viewed head-on: N.L =
// N.V = N.H = V.H = 1, so F = F0 = 0.04, D = 1/pi (alpha = 1) and V = 0.5 / (N.L + N.V) = 0.25: f = 0.96 c /
// pi + 0.04 / (4 pi), sRGB-encoded.
Pixel lambertianPlanePixel() {
    const float pi = 3.14159265f;
    const Material m = lambertianPlaneMaterial();
    Pixel p;
    for (int c = 0; c < 3; ++c) p[c] = srgb(0.96f * m.baseColorFactor[c] / pi + 0.04f / (4.0f * pi));
    p[3] = 1.0f;
    return p;
}

} // namespace

TEST_CASE("an unlit material renders its base colour, sRGB-encoded, on both backends", "[renderer-gpu]") {
    Material m;
    m.type = "unlit";
    m.baseColorFactor = {0.5f, 0.25f, 0.05f, 1.0f};
    const Scene scene = quadScene(m);
    RenderSettings settings;
    settings.toneMapper = ToneMapper::None;
    settings.msaa = 1;
    const Pixel expected{srgb(0.5f), srgb(0.25f), srgb(0.05f), 1.0f};
    requireOnBothBackends(scene, settings, [&](uint32_t, uint32_t) { return expected; });
}

TEST_CASE("a lit Lambertian plane facing a head-on sun reflects E c (1 - F) / pi plus its specular peak",
          "[renderer-gpu]") {
    const Pixel expected = lambertianPlanePixel();
    requireOnBothBackends(sunlitQuad(lambertianPlaneMaterial()), bareSettings(),
                          [&](uint32_t, uint32_t) { return expected; });
}

TEST_CASE("a node whose transform mirrors draws its clockwise triangles as front faces, as glTF says",
          "[renderer-gpu]") {
    // The plane above, its node scaled by -1 along x: the same plane, its triangles now clockwise on screen,
    // lit as before. Scaled by -1 along z instead, its front (normal and winding together) faces away, and a
    // single-sided material shows nothing there.
    const Pixel lit = lambertianPlanePixel();
    RenderSettings settings = bareSettings();
    settings.shadows = false;
    Scene scene = sunlitQuad(lambertianPlaneMaterial());
    scene.nodes[0].scale = {-1, 1, 1};
    scene.touch();
    requireOnBothBackends(scene, settings, [&](uint32_t, uint32_t) { return lit; });
    scene.nodes[0].scale = {1, 1, -1};
    scene.touch();
    const Pixel background{srgb(settings.clearColor.r), srgb(settings.clearColor.g),
                           srgb(settings.clearColor.b), 1.0f};
    requireOnBothBackends(scene, settings, [&](uint32_t, uint32_t) { return background; });
}

TEST_CASE(
    "KHR_materials_ior and _specular set the dielectric lobe's F0 and strength, and metallic mixes lobes",
    "[renderer-gpu][materials]") {
    // The plane above under the same sun, with the dielectric lobe changed: ior 2.4 gives F0 = ((2.4 - 1) /
    // (2.4 + 1))^2, the specular colour scales it per channel (clamped to 1), the specular factor scales the
    // lobe: F = w Schlick(F0). glTF's material = mix(dielectric, metal, metallic), the metal's Fresnel from
    // the base colour. With this lobe's larger share the view's slant off the axis at each pixel counts (the
    // orthographic camera's V is toward its position): D = 1 / pi at roughness 1, V = 0.5 / (1 + N.V).
    const float pi = 3.14159265f;
    struct Case {
        float metallic, ior, specular;
        glm::vec3 specularColor;
    };
    for (const Case& k :
         {Case{0.0f, 2.4f, 0.5f, {1.0f, 0.5f, 8.0f}}, Case{0.5f, 2.4f, 0.5f, {1.0f, 0.5f, 8.0f}},
          Case{0.5f, 1.5f, 1.0f, {1.0f, 1.0f, 1.0f}}}) {
        Material m = lambertianPlaneMaterial();
        m.metallicFactor = k.metallic;
        m.ior = k.ior;
        m.specularFactor = k.specular;
        m.specularColorFactor = k.specularColor;
        const Scene scene = sunlitQuad(m);
        const RenderSettings settings = bareSettings();
        const float r = (k.ior - 1) / (k.ior + 1);
        auto expected = [&](uint32_t x, uint32_t y) {
            const glm::vec3 position(-1.0f + (float(x) + 0.5f) / 8.0f, 1.0f - (float(y) + 0.5f) / 8.0f, 0.0f);
            const glm::vec3 V = glm::normalize(glm::vec3(0, 0, 2) - position), L(0, 0, 1);
            const float VdotH = glm::dot(V, glm::normalize(V + L)), lobe = 0.5f / (1.0f + V.z) / pi;
            const float schlick = std::pow(1.0f - VdotH, 5.0f);
            Pixel p;
            for (int c = 0; c < 3; ++c) {
                const float base = m.baseColorFactor[c], f0 = std::min(r * r * k.specularColor[c], 1.0f);
                const float F = k.specular * (f0 + (1 - f0) * schlick), metalF = base + (1 - base) * schlick;
                const float dielectric = (1 - F) * base / pi + F * lobe, metal = metalF * lobe;
                p[c] = srgb((1 - k.metallic) * dielectric + k.metallic * metal);
            }
            p[3] = 1.0f;
            return p;
        };
        INFO("metallic " << k.metallic << ", ior " << k.ior << ", F0 " << r * r);
        requireOnBothBackends(scene, settings, expected);
    }
}

TEST_CASE(
    "KHR_materials_pbrSpecularGlossiness: F0 the specular colour, the diffuse less its largest channel, "
    "roughness 1 - glossiness, on both backends and in the reference",
    "[renderer-gpu][materials][reference]") {
    // The sun-lit plane with a specular-glossiness material: glossiness 0 gives roughness 1 (D = 1 / pi, V =
    // 0.5 / (1 + n.v)); F = Schlick(specular) per channel; c_diff = diffuse (1 - 0.5).
    const float pi = 3.14159265f;
    const glm::vec3 diffuse(0.8f, 0.5f, 0.2f), specular(0.5f, 0.3f, 0.1f);
    Material m;
    m.specularGlossiness = true;
    m.baseColorFactor = glm::vec4(diffuse, 1.0f);
    m.metallicFactor = 0.0f;
    m.specularColorFactor = specular / 0.04f;
    m.glossinessFactor = 0.0f;
    const Scene scene = sunlitQuad(m);
    auto expected = [&](float x, float y) {
        const glm::vec3 position(-1.0f + x / 8.0f, 1.0f - y / 8.0f, 0.0f);
        const glm::vec3 V = glm::normalize(glm::vec3(0, 0, 2) - position), L(0, 0, 1);
        const float VdotH = glm::dot(V, glm::normalize(V + L)), lobe = 0.5f / (1.0f + V.z) / pi;
        glm::vec3 out;
        for (int c = 0; c < 3; ++c) {
            const float F = specular[c] + (1 - specular[c]) * std::pow(1.0f - VdotH, 5.0f);
            out[c] = (1 - F) * diffuse[c] * 0.5f / pi + F * lobe;
        }
        return out;
    };
    requireOnBothBackends(scene, bareSettings(), [&](uint32_t x, uint32_t y) {
        const glm::vec3 c = expected(float(x) + 0.5f, float(y) + 0.5f);
        return Pixel{srgb(c.r), srgb(c.g), srgb(c.b), 1.0f};
    });
    ReferenceSettings reference;
    reference.width = reference.height = 16;
    reference.samplesPerPixel = 4;
    reference.ambient = glm::dvec3(0.0);
    reference.defaultLight = false;
    reference.shadows = false;
    const ImageRGBA32F image = renderReference(scene, orthographic(), reference);
    float worst = 0;
    for (uint32_t y = 0; y < 16; ++y)
        for (uint32_t x = 0; x < 16; ++x) {
            const glm::vec3 truth = expected(float(x) + 0.5f, float(y) + 0.5f);
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, std::abs(image.pixels[size_t(y) * 16 + x][size_t(c)] - truth[c]));
        }
    CHECK(worst <= 1e-3f);
}

TEST_CASE("KHR_materials_clearcoat layers a coat's lobe over the material and takes its Fresnel from below",
          "[renderer-gpu][materials]") {
    // The plane above under the same sun: a rough white dielectric under a coat of strength 0.6 and roughness
    // 0.5. f = f_base (1 - 0.6 F_c(n.v)) + 0.6 F_c(v.h) D V with the coat's F0 0.04 and alpha 0.25.
    const float pi = 3.14159265f, coat = 0.6f, alpha = 0.25f;
    Material m = lambertianPlaneMaterial();
    m.clearcoatFactor = coat;
    m.clearcoatRoughnessFactor = 0.5f;
    const Scene scene = sunlitQuad(m);
    const RenderSettings settings = bareSettings();
    auto schlick = [](float f0, float cosine) { return f0 + (1 - f0) * std::pow(1 - cosine, 5.0f); };
    auto expected = [&](uint32_t x, uint32_t y) {
        const glm::vec3 position(-1.0f + (float(x) + 0.5f) / 8.0f, 1.0f - (float(y) + 0.5f) / 8.0f, 0.0f);
        const glm::vec3 V = glm::normalize(glm::vec3(0, 0, 2) - position), L(0, 0, 1),
                        H = glm::normalize(V + L);
        const float NdotV = V.z, NdotH = H.z, VdotH = glm::dot(V, H), a2 = alpha * alpha;
        const float d = NdotH * NdotH * (a2 - 1) + 1, D = a2 / (pi * d * d);
        const float visibility =
            0.5f / (std::sqrt(NdotV * NdotV * (1 - a2) + a2) + NdotV * std::sqrt(1 - a2 + a2));
        const float coatLobe = coat * schlick(0.04f, VdotH) * D * visibility;
        const float below = 1 - coat * schlick(0.04f, NdotV);
        const float baseF = schlick(0.04f, VdotH), baseLobe = 0.5f / (1.0f + NdotV) / pi;
        Pixel p;
        for (int c = 0; c < 3; ++c)
            p[c] = srgb(((1 - baseF) * m.baseColorFactor[c] / pi + baseF * baseLobe) * below + coatLobe);
        p[3] = 1.0f;
        return p;
    };
    requireOnBothBackends(scene, settings, expected);
}

TEST_CASE("KHR_materials_sheen: the GPU's sheen lobe and albedo scaling agree with the CPU reference's",
          "[renderer-gpu][materials][reference]") {
    // A red quad with an orange sheen, turned 60 degrees from the view (sheen gathers at grazing angles), lit
    // by a sun from beside the camera: the sheen's Charlie lobe, and the material below scaled by 1 - E at
    // the view and the light, E being each side's own integral of the lobe (the GPU's table, the
    // reference's).
    Material m;
    m.baseColorFactor = {0.6f, 0.1f, 0.1f, 1.0f};
    m.metallicFactor = 0.0f;
    m.roughnessFactor = 0.8f;
    m.sheenColorFactor = {1.0f, 0.6f, 0.2f};
    m.sheenRoughnessFactor = 0.5f;
    Scene scene = sunlitQuad(m, 30.0f, 3.0f);
    scene.nodes[0].rotation = glm::angleAxis(glm::radians(60.0f), glm::vec3(0, 1, 0));
    scene.touch();
    RenderSettings settings;
    settings.ambient = glm::vec3(0.0f);
    settings.shadows = false;
    ReferenceSettings reference;
    reference.width = reference.height = 16;
    reference.samplesPerPixel = 16;
    reference.ambient = glm::dvec3(0.0);
    reference.defaultLight = false;
    reference.shadows = false;
    const ImageRGBA32F truth =
        toneMap(renderReference(scene, orthographic(), reference), ToneMapper::KhronosNeutral, 1.0f);
    for (Backend b : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(b));
        DeviceStats stats;
        const ImageRGBA32F gpu = toRGBA32F(render(b, scene, settings, stats));
        CHECK(stats.validationErrors + stats.validationWarnings == 0);
        // The quad's middle columns, away from its edges (where the reference's 16 samples and the GPU's
        // MSAA cover differently).
        float worst = 0, sheenShare = 0;
        for (uint32_t y = 3; y < 13; ++y)
            for (uint32_t x = 6; x < 10; ++x) {
                const size_t i = size_t(y) * 16 + x;
                for (int c = 0; c < 3; ++c)
                    worst = std::max(worst, std::abs(gpu.pixels[i][size_t(c)] - truth.pixels[i][size_t(c)]));
                sheenShare = std::max(sheenShare, truth.pixels[i][1]); // green: nearly all sheen
            }
        std::printf("%s sheen against the CPU reference: worst channel %.4f (green up to %.3f)\n",
                    toString(b), double(worst), double(sheenShare));
        CHECK(sheenShare > 0.1f);
        CHECK(worst <= 3.0f / 255);
    }
}

namespace {

// A transmissive quad (or, with a thickness, a slab of that depth, closed in front and behind) in front of
// an unlit backdrop that fills the view, under a sun of `sun` lux shining at it head-on, from behind or from
// the front.
struct GlassCase {
    const char* name;
    float transmission, metallic, roughness, sun;
    bool sunBehind;
    float thickness;
    glm::vec3 attenuationColor;
};
constexpr glm::vec3 kBackdropColor(0.2f, 0.6f, 0.9f);
const GlassCase kGlassCases[] = {
    {"clear thin wall", 1.0f, 0.0f, 0.0f, 0.0f, false, 0.0f, glm::vec3(1.0f)},
    {"rough half-metal wall lit from behind", 0.5f, 0.5f, 1.0f, 2.0f, true, 0.0f, glm::vec3(1.0f)},
    {"rough half-transmitting wall lit from the front", 0.5f, 0.0f, 1.0f, 2.0f, false, 0.0f, glm::vec3(1.0f)},
    {"absorbing slab", 1.0f, 0.0f, 0.0f, 0.0f, false, 0.5f, glm::vec3(0.5f, 0.8f, 1.0f)}};

Scene glassInFrontOfBackdrop(const GlassCase& k) {
    Material glass;
    glass.baseColorFactor = {0.8f, 0.5f, 0.2f, 1.0f};
    glass.metallicFactor = k.metallic;
    glass.roughnessFactor = k.roughness;
    glass.transmissionFactor = k.transmission;
    glass.thicknessFactor = k.thickness;
    glass.attenuationDistance = 1.0f;
    glass.attenuationColor = k.attenuationColor;
    Scene scene = sunlitQuad(glass, k.sunBehind ? 180.0f : 0.0f, k.sun);
    // Wider than the view, so that the reference's rays, slanted toward the orthographic camera's position,
    // leave the slab through its back.
    for (glm::vec3& p : scene.meshes[0].primitives[0].positions) p *= glm::vec3(2, 2, 1);
    scene.meshes[0].primitives[0].bounds = {};
    for (const glm::vec3& p : scene.meshes[0].primitives[0].positions)
        scene.meshes[0].primitives[0].bounds.add(p);
    if (k.thickness > 0) {
        // The slab's back: the quad facing -Z (which the GPU culls; the reference's ray leaves through it).
        Primitive back = scene.meshes[0].primitives[0];
        for (glm::vec3& p : back.positions) p.z = -k.thickness;
        back.normals.assign(4, {0, 0, -1});
        back.indices = {0, 2, 1, 0, 3, 2};
        back.bounds = {};
        for (const glm::vec3& p : back.positions) back.bounds.add(p);
        scene.meshes[0].primitives.push_back(back);
    }
    Material backdrop;
    backdrop.type = "unlit";
    backdrop.baseColorFactor = glm::vec4(kBackdropColor, 1.0f);
    scene.materials.push_back(backdrop);
    Mesh wall{"backdrop", {scene.meshes[0].primitives[0]}};
    wall.primitives[0].material = 1;
    scene.meshes.push_back(wall);
    Node behind;
    behind.mesh = 1;
    behind.translation = {0, 0, -1};
    behind.scale = {2, 2, 1};
    scene.nodes.push_back(behind);
    scene.roots.push_back(int(scene.nodes.size() - 1));
    scene.touch();
    return scene;
}

// What the glass returns at (x, y) of the 16 x 16 view, linear. A thin wall lets through t (1 - metallic) (1
// - F(n.v)) base c of the backdrop (which is also every mip level's colour, so a rough wall blurs nothing
// away), and from a sun behind it the mirrored GGX lobe: (1 - F(v.h)) base D V n.l E, D = 1 / pi and V = 0.5
// / (1 + n.v) at roughness 1. A sun in front meets the material's BRDF with its diffuse lobe scaled by 1 - t:
// the dielectric's (1 - F) base (1 - t) / pi + F D V mixed with the metal's F_metal D V. A medium absorbs
// along the ray's length d inside it: a factor attenuationColour^(d / attenuationDistance), d = the thickness
// (the GPU's) or, `refractedChord`, the thickness over the cosine of the ray refracted into it (the
// geometry's, the reference's).
glm::vec3 expectedThroughGlass(const GlassCase& k, float x, float y, bool refractedChord = false) {
    const float pi = 3.14159265f;
    const glm::vec3 position(-1.0f + x / 8.0f, 1.0f - y / 8.0f, 0.0f);
    const glm::vec3 V = glm::normalize(glm::vec3(0, 0, 2) - position), mirroredL(0, 0, 1);
    const float NdotV = V.z, VdotH = glm::dot(V, glm::normalize(V + mirroredL));
    auto passed = [](float cosine) { return 1 - (0.04f + 0.96f * std::pow(1 - cosine, 5.0f)); };
    const float lobe = 0.5f / (1.0f + NdotV) / pi;
    const glm::vec3 base(0.8f, 0.5f, 0.2f);
    const float cosInside = std::sqrt(1 - (1 - NdotV * NdotV) / (1.5f * 1.5f));
    const float depth = refractedChord ? k.thickness / cosInside : k.thickness;
    const glm::vec3 absorbed = glm::pow(k.attenuationColor, glm::vec3(depth));
    const glm::vec3 through = passed(NdotV) * base * kBackdropColor * absorbed +
                              (k.sunBehind ? passed(VdotH) * base * lobe * k.sun : glm::vec3(0.0f));
    glm::vec3 reflected(0.0f);
    if (!k.sunBehind) {
        const float F = 1 - passed(VdotH), schlick = std::pow(1 - VdotH, 5.0f);
        const glm::vec3 dielectric = (1 - F) * base * (1 - k.transmission) / pi + F * lobe,
                        metal = (base + (1.0f - base) * schlick) * lobe;
        reflected = glm::mix(dielectric, metal, k.metallic) * k.sun;
    }
    return k.transmission * (1 - k.metallic) * through + reflected;
}

} // namespace

TEST_CASE("KHR_materials_transmission and _volume let the opaque image through a thin wall or a medium",
          "[renderer-gpu][materials]") {
    for (const GlassCase& k : kGlassCases) {
        INFO(k.name);
        RenderSettings settings = bareSettings();
        settings.defaultLight = false;
        settings.shadows = false;
        requireOnBothBackends(glassInFrontOfBackdrop(k), settings, [&](uint32_t x, uint32_t y) {
            const glm::vec3 c = expectedThroughGlass(k, float(x) + 0.5f, float(y) + 0.5f);
            return Pixel{srgb(c.r), srgb(c.g), srgb(c.b), 1.0f};
        });
    }
}

TEST_CASE("the CPU reference follows the light a thin wall lets through, and refracts across a medium",
          "[reference][materials]") {
    // The same scenes: the reference draws directions from the wall's lobe and, in the slab, refracts the
    // ray in at the front and out at the back, absorbing it over the path between. Smooth, each pixel is the
    // worked-out value; rough, the lobe's mean Fresnel over its directions stands where the GPU takes F(n.v),
    // so only the image's mean is compared (measured: 4.7 % darker).
    ReferenceSettings reference;
    reference.width = reference.height = 16;
    reference.ambient = glm::dvec3(0.0);
    reference.defaultLight = false;
    reference.shadows = false;
    for (const GlassCase& k : kGlassCases) {
        INFO(k.name);
        const bool rough = k.roughness > 0;
        reference.samplesPerPixel = rough ? 64 : 4;
        const ImageRGBA32F image = renderReference(glassInFrontOfBackdrop(k), orthographic(), reference);
        float worst = 0;
        double sum = 0, expectedSum = 0;
        for (uint32_t y = 0; y < 16; ++y)
            for (uint32_t x = 0; x < 16; ++x) {
                const glm::vec3 truth = expectedThroughGlass(k, float(x) + 0.5f, float(y) + 0.5f, true);
                for (int c = 0; c < 3; ++c) {
                    const float value = image.pixels[size_t(y) * 16 + x][size_t(c)];
                    worst = std::max(worst, std::abs(value - truth[c]));
                    sum += value;
                    expectedSum += truth[c];
                }
            }
        std::printf("reference through the %s: worst pixel off by %.4f, mean %.4f of the worked-out\n",
                    k.name, double(worst), sum / expectedSum);
        if (rough)
            CHECK(sum / expectedSum == Approx(1.0).margin(0.1));
        else
            CHECK(worst <= 3e-3f);
    }
}

TEST_CASE("the GPU renderer agrees with the CPU reference on the default scene",
          "[renderer-gpu][reference]") {
    const Scene scene = makeDefaultScene();
    constexpr uint32_t kWidth = 160, kHeight = 90;
    const View view = frameBounds(scene.worldBounds(), float(kWidth) / float(kHeight), 0.3f, 0.3f, 0.75f);
    ReferenceSettings reference;
    reference.width = kWidth;
    reference.height = kHeight;
    reference.samplesPerPixel = 16;
    const ImageRGBA32F truth =
        toneMap(renderReference(scene, view, reference), ToneMapper::KhronosNeutral, 1.0f);
    writePng(std::filesystem::path(std::getenv("FACET_TEST_OUTPUT")) / "reference" /
                 "default-scene-reference.png",
             truth);
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        const test::RenderedScene rendered =
            test::renderScene(backend, scene, view, RenderSettings{}, kWidth, kHeight);
        CHECK(rendered.stats.validationErrors + rendered.stats.validationWarnings == 0);
        const ImageRGBA32F gpu = toRGBA32F(rendered.output);
        writePng(std::filesystem::path(std::getenv("FACET_TEST_OUTPUT")) / "reference" /
                     ("default-scene-" + std::string(toString(backend)) + ".png"),
                 gpu);
        double squared = 0;
        size_t within = 0;
        for (size_t i = 0; i < gpu.pixels.size(); ++i) {
            float worst = 0;
            for (int c = 0; c < 3; ++c) {
                const double d = double(gpu.pixels[i][c]) - double(truth.pixels[i][c]);
                squared += d * d;
                worst = std::max(worst, float(std::fabs(d)));
            }
            within += worst <= 4.0f / 255;
        }
        const double psnr = 10 * std::log10(1.0 / (squared / double(gpu.pixels.size() * 3)));
        std::printf("%s against the CPU reference (16 spp): PSNR %.2f dB, %.1f%% of pixels within 4/255\n",
                    toString(backend), psnr, 100.0 * double(within) / double(gpu.pixels.size()));
        // Measured 30.8 dB on Mesa: most of the difference is the floor checker, which the GPU minifies
        // through mipmaps and the reference by averaging 16 samples of the base level.
        CHECK(psnr >= 28.0);
    }
}

TEST_CASE("a second scene on the same renderer uses its own samplers", "[renderer-gpu]") {
    // One textured quad whose UVs run past 1: clamped in the first scene, repeated in the second.
    auto scene = [](WrapMode wrap) {
        Material m;
        m.type = "unlit";
        m.baseColor.texture = 0;
        m.baseColor.transform.scale = glm::vec2(3.0f);
        Scene s = quadScene(m);
        s.images.push_back({"two texels", 2, 1, {255, 0, 0, 255, 0, 0, 255, 255}});
        SceneTexture t;
        t.image = 0;
        t.sampler.minFilter = t.sampler.magFilter = Filter::Nearest;
        t.sampler.mipFilter = MipFilter::None;
        t.sampler.wrapU = t.sampler.wrapV = wrap;
        s.textures.push_back(t);
        return s;
    };
    const Scene clamped = scene(WrapMode::ClampToEdge), repeated = scene(WrapMode::Repeat);
    RenderSettings settings;
    settings.toneMapper = ToneMapper::None;
    settings.msaa = 1;
    for (Backend b : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(b));
        DeviceStats stats;
        const TextureData fresh = render(b, repeated, settings, stats);
        DeviceDesc desc = test::testDeviceDesc();
        desc.backend = b;
        Device device = Device::create(desc);
        SceneRenderer renderer(device, std::filesystem::path(FACET_SOURCE_DIR) / "shaders");
        Texture target =
            device.createTexture({.format = Format::RGBA8_SRGB,
                                  .width = 16,
                                  .height = 16,
                                  .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc,
                                  .name = "out"});
        for (const Scene* s : {&clamped, &repeated}) {
            renderer.setScene(*s);
            CommandList commands = device.createCommandList();
            renderer.render(commands, target, orthographic(), settings);
            device.submit(commands);
        }
        const TextureData reused = target.read();
        CHECK(reused.bytes == fresh.bytes);
    }
}

TEST_CASE("selecting a material variant recolours the next frame of the same renderer, on both backends",
          "[renderer-gpu][variants]") {
    Material red, blue;
    red.type = blue.type = "unlit";
    red.baseColorFactor = {1, 0, 0, 1};
    blue.baseColorFactor = {0, 0, 1, 1};
    Scene scene = quadScene(red);
    scene.materials.push_back(blue);
    scene.materialVariants = {"blue"};
    Primitive& quad = scene.meshes[0].primitives[0];
    quad.baseMaterial = 0;
    quad.variantMaterials = {{0, 1}};
    RenderSettings settings;
    settings.toneMapper = ToneMapper::None;
    settings.msaa = 1;
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(backend));
        DeviceDesc desc = test::testDeviceDesc();
        desc.backend = backend;
        Device device = Device::create(desc);
        {
            SceneRenderer renderer(device, std::filesystem::path(FACET_SOURCE_DIR) / "shaders");
            renderer.setScene(scene);
            Texture output =
                device.createTexture({.format = Format::RGBA8_SRGB,
                                      .width = 8,
                                      .height = 8,
                                      .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc,
                                      .name = "output"});
            auto frame = [&] {
                CommandList commands = device.createCommandList("frame");
                renderer.render(commands, output, orthographic(), settings);
                device.submit(commands);
                return output.read();
            };
            test::requireImage(
                frame(),
                [](uint32_t, uint32_t) {
                    return Pixel{1, 0, 0, 1};
                },
                1.0f / 255);
            selectMaterialVariant(scene, "blue");
            test::requireImage(
                frame(),
                [](uint32_t, uint32_t) {
                    return Pixel{0, 0, 1, 1};
                },
                1.0f / 255);
            selectMaterialVariant(scene, "");
            test::requireImage(
                frame(),
                [](uint32_t, uint32_t) {
                    return Pixel{1, 0, 0, 1};
                },
                1.0f / 255);
        }
        CHECK(device.stats().validationErrors + device.stats().validationWarnings == 0);
        CHECK(device.stats().totalLiveObjects() == 0);
        selectMaterialVariant(scene, "");
    }
}

namespace {

// A lit quad whose corners a morph target pushes toward the camera and two joints then move apart; and the
// same quad with those positions worked out here, drawn without either.
std::pair<Scene, Scene> posedAndWorkedQuads() {
    Material m;
    m.baseColorFactor = {0.8f, 0.5f, 0.2f, 1.0f};
    Scene posed = quadScene(m);
    Primitive& quad = posed.meshes[0].primitives[0];
    quad.joints0.assign(4, glm::uvec4(0, 1, 0, 0));
    quad.weights0 = {{1, 0, 0, 0}, {0.25f, 0.75f, 0, 0}, {0, 1, 0, 0}, {0.5f, 0.5f, 0, 0}};
    MorphTarget forward;
    forward.positions = {{0, 0, 0.5f}, {0, 0.2f, 0}, {0.1f, 0, 0}, {0, 0, 0.3f}};
    quad.targets = {forward};
    posed.nodes[0].weights = {0.6f};
    posed.nodes[0].skin = 0;
    for (const glm::vec3& t : {glm::vec3(-0.2f, 0, 0), glm::vec3(0.3f, 0.1f, -0.5f)}) {
        Node joint;
        joint.translation = t;
        posed.nodes.push_back(joint);
        posed.roots.push_back(int(posed.nodes.size() - 1));
    }
    const glm::mat4 inverseBind = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 0.1f));
    posed.skins.push_back({"pair", {1, 2}, {glm::mat4(1.0f), inverseBind}});
    posed.touch();

    Scene worked = quadScene(m);
    Primitive& plain = worked.meshes[0].primitives[0];
    const glm::mat4 joints[2] = {glm::translate(glm::mat4(1.0f), glm::vec3(-0.2f, 0, 0)),
                                 glm::translate(glm::mat4(1.0f), glm::vec3(0.3f, 0.1f, -0.5f)) * inverseBind};
    for (size_t v = 0; v < 4; ++v) {
        const glm::vec4 morphed(quad.positions[v] + 0.6f * forward.positions[v], 1.0f);
        plain.positions[v] = glm::vec3(quad.weights0[v].x * (joints[0] * morphed) +
                                       quad.weights0[v].y * (joints[1] * morphed));
    }
    plain.bounds = {};
    for (const glm::vec3& p : plain.positions) plain.bounds.add(p);
    worked.touch();

    return {std::move(posed), std::move(worked)};
}

View wideOrthographic() {
    View view = orthographic();
    view.projection = glm::orthoRH_ZO(-1.6f, 1.6f, -1.6f, 1.6f, 0.1f, 10.0f);
    return view;
}

} // namespace

TEST_CASE("the CPU reference morphs, then skins, each vertex as glTF defines", "[reference][skin][morph]") {
    const auto [posed, worked] = posedAndWorkedQuads();
    ReferenceSettings reference;
    reference.width = reference.height = 24;
    reference.samplesPerPixel = 4;
    const View view = wideOrthographic();
    const ImageRGBA32F a = renderReference(posed, view, reference);
    const ImageRGBA32F b = renderReference(worked, view, reference);
    REQUIRE(a.pixels.size() == b.pixels.size());
    // The same triangles up to float rounding of the positions: identical pixels except where a sample lands
    // within rounding of an edge. The posed quad's normals are skinned too; a translation-only skin keeps
    // them (and the morph has no normal displacements).
    auto rgb = [](const std::array<float, 4>& p) { return glm::vec3(p[0], p[1], p[2]); };
    size_t differing = 0, covered = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i) {
        differing += glm::length(rgb(a.pixels[i]) - rgb(b.pixels[i])) > 1e-3f;
        covered += glm::length(rgb(b.pixels[i]) - glm::vec3(0.02f, 0.02f, 0.025f)) > 0.01f;
    }
    INFO(differing << " of " << a.pixels.size() << " pixels differ; the quad covers " << covered);
    CHECK(covered > a.pixels.size() / 4);
    CHECK(differing <= 2);
}

TEST_CASE("the GPU renderer morphs, then skins, each vertex as glTF defines, on both backends",
          "[renderer-gpu][skin][morph]") {
    // The same pair of quads as above, through the whole renderer: deformed on the GPU, or placed where the
    // test worked the vertices out.
    const auto [posed, worked] = posedAndWorkedQuads();
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(backend));
        const test::RenderedScene a = test::renderScene(backend, posed, wideOrthographic(), {}, 48, 48);
        const test::RenderedScene b = test::renderScene(backend, worked, wideOrthographic(), {}, 48, 48);
        CHECK(a.stats.validationErrors + a.stats.validationWarnings == 0);
        const double db = test::psnr(a.output, b.output);
        std::printf("%s: the quad skinned and morphed on the GPU against its worked-out positions: %.1f dB\n",
                    toString(backend), db);
        CHECK(db >= 45.0);
    }
}

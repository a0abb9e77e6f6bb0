// What the renderer leaves out, on both backends: primitives outside the view, binds that change nothing,
// uploads of unchanged data, and shader bindings a material does not use.
#include "facet/facet.hpp"
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/material_variant.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "test_context.hpp"

#include <catch2/catch.hpp>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <set>

using namespace facet;
using namespace facet::renderer;

namespace {

// Quads of side 1 centred at the given x positions, each with its own material.
Scene quadRow(const std::vector<float>& xs) {
    Scene s;
    for (size_t i = 0; i < xs.size(); ++i) {
        Material m;
        m.baseColorFactor = glm::vec4(0.2f + 0.2f * float(i), 0.5f, 0.7f, 1.0f);
        s.materials.push_back(m);
        Primitive quad;
        quad.positions = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}};
        quad.normals.assign(4, {0, 0, 1});
        quad.indices = {0, 1, 2, 0, 2, 3};
        quad.material = int(i);
        for (const glm::vec3& p : quad.positions) quad.bounds.add(p);
        s.meshes.push_back({"quad", {quad}});
        Node n;
        n.mesh = int(i);
        n.translation = {xs[i], 0, 0};
        s.nodes.push_back(n);
        s.roots.push_back(int(i));
    }
    s.touch();
    return s;
}

View orthographic(float x = 0) {
    View v;
    v.position = {x, 0, 2};
    v.view = glm::lookAt(v.position, glm::vec3(x, 0, 0), glm::vec3(0, 1, 0));
    v.projection = glm::orthoRH_ZO(-1.0f, 1.0f, -1.0f, 1.0f, 0.1f, 10.0f);
    return v;
}

struct Harness {
    Device device;
    SceneRenderer renderer;
    Texture output;
    explicit Harness(Backend backend)
        : device(Device::create([&] {
              DeviceDesc d = test::testDeviceDesc();
              d.backend = backend;
              return d;
          }())),
          renderer(device, std::filesystem::path(FACET_SOURCE_DIR) / "shaders") {
        output = device.createTexture({.format = Format::RGBA8_SRGB,
                                       .width = 32,
                                       .height = 32,
                                       .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc,
                                       .name = "output"});
    }
    FrameStats frame(const View& view, const RenderSettings& settings = {}) {
        CommandList commands = device.createCommandList("frame");
        const FrameStats stats = renderer.render(commands, output, view, settings);
        device.submit(commands);
        device.waitIdle();
        return stats;
    }
};

} // namespace

TEST_CASE("primitives wholly outside the view are culled, partly visible ones drawn",
          "[renderer-gpu][skip]") {
    // In view, straddling the right edge, far to the right.
    const Scene scene = quadRow({0.0f, 1.2f, 50.0f});
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(backend));
        Harness h(backend);
        h.renderer.setScene(scene);
        RenderSettings culling;
        const FrameStats with = h.frame(orthographic(), culling);
        const TextureData culledImage = h.output.read();
        RenderSettings everything;
        everything.frustumCulling = false;
        const FrameStats without = h.frame(orthographic(), everything);
        CHECK(with.submitted == 3);
        CHECK(with.culled == 1);
        CHECK(with.draws == 2);
        CHECK(without.culled == 0);
        CHECK(without.draws == 3);
        CHECK(culledImage.bytes == h.output.read().bytes); // what was culled could not have been seen
        CHECK(h.device.stats().validationErrors + h.device.stats().validationWarnings == 0);
    }
}

TEST_CASE("a static scene uploads nothing but a moved camera, and a touched node only its own slot",
          "[renderer-gpu][skip]") {
    Scene scene = quadRow({-0.5f, 0.5f});
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(backend));
        scene.nodes[1].translation.y = 0.0f;
        scene.touch();
        Harness h(backend);
        h.renderer.setScene(scene);
        h.frame(orthographic());
        const FrameStats still = h.frame(orthographic());
        const FrameStats moved = h.frame(orthographic(0.1f));
        scene.nodes[1].translation.y = 0.25f;
        scene.touch();
        const FrameStats touched = h.frame(orthographic(0.1f));
        std::printf("%s: bytes uploaded per frame: static %llu, camera moved %llu, one node moved %llu\n",
                    toString(backend), (unsigned long long)still.bytesUploaded,
                    (unsigned long long)moved.bytesUploaded, (unsigned long long)touched.bytesUploaded);
        CHECK(still.bytesUploaded == 0);
        CHECK(moved.bytesUploaded == sizeof(glm::mat4) + sizeof(glm::vec4)); // the camera block
        CHECK(touched.bytesUploaded == 2 * sizeof(glm::mat4));               // one object slot
        CHECK(h.device.stats().validationErrors + h.device.stats().validationWarnings == 0);
    }
}

TEST_CASE("the renderer binds per change of state, not per draw, and the RHI drops binds that change nothing",
          "[renderer-gpu][skip]") {
    // Twenty instances of one mesh and one material: one draw's binds, whether drawn as 20 draws or one.
    Scene shared = quadRow({0.0f});
    for (int i = 1; i < 20; ++i) {
        Node n = shared.nodes[0];
        n.translation = {-0.9f + 0.09f * float(i), 0, -0.01f * float(i)};
        shared.nodes.push_back(n);
        shared.roots.push_back(i);
    }
    shared.touch();
    const Scene grid = makeDefaultScene();
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        INFO(toString(backend));
        Harness h(backend);
        h.renderer.setScene(shared);
        // The forward pass's binds alone first; the default scene's frame below has its shadow passes too.
        RenderSettings unshadowed;
        unshadowed.shadows = false;
        RenderSettings plain = unshadowed;
        plain.instancing = false;
        h.frame(orthographic(), plain);
        const FrameStats separate = h.frame(orthographic(), plain);
        const FrameStats instanced = h.frame(orthographic(), unshadowed);
        h.renderer.setScene(grid);
        const View view = frameBounds(grid.worldBounds(), 1.0f);
        // The first frame: the second would keep every shadow-map layer and draw none into them.
        const FrameStats defaults = h.frame(view);
        h.frame(view);
        std::printf(
            "%s: binds requested / issued per frame: one mesh x 20 instances %u / %u in 20 draws, %u / %u in "
            "one, default scene (%u draws, %u into shadow maps) %u / %u\n",
            toString(backend), separate.bindsRequested, separate.bindsIssued, instanced.bindsRequested,
            instanced.bindsIssued, defaults.draws, defaults.shadowDraws, defaults.bindsRequested,
            defaults.bindsIssued);
        CHECK(separate.draws == 20);
        CHECK(separate.instances == 20);
        CHECK(instanced.draws == 1);
        CHECK(instanced.instances == 20);
        CHECK(separate.bindsRequested == instanced.bindsRequested);
        // A pipeline, its four frame resources, a material, two streams and indices; then the tone-mapping
        // pass's pipeline, image and block.
        CHECK(separate.bindsRequested == 12);
        // Binding everything before every draw asked for about ten binds a draw.
        CHECK(defaults.shadowDraws > 0);
        CHECK(defaults.bindsRequested < 5 * (defaults.draws + defaults.shadowDraws));
        // OpenGL's binding cache can only drop binds; Vulkan writes a changed descriptor set whole, so that
        // its issued count is not comparable.
        if (backend == Backend::OpenGL) CHECK(defaults.bindsIssued < defaults.bindsRequested);
    }
}

TEST_CASE("a variant's shader declares only the bindings and inputs its material uses",
          "[renderer-gpu][skip]") {
    struct Case {
        const char* what;
        Material material;
        PrimitiveTraits traits;
        std::set<std::string> images;
        std::set<uint32_t>
            inputs; // vertex locations: 0 position, 1 normal, 2 tangent, 3 uv0, 4 uv1, 5 colour
    };
    std::vector<Case> cases;
    cases.push_back({"plain", Material{}, {true, false, true}, {}, {0, 1}});
    cases.push_back({"plain with vertex colours", Material{}, {false, true, false}, {}, {0, 1, 5}});
    Material colour;
    colour.baseColor.texture = 0;
    cases.push_back({"base colour map", colour, {true, false, false}, {"baseColorMap"}, {0, 1, 3}});
    Material normal;
    normal.normal.texture = 0;
    cases.push_back({"normal map with tangents", normal, {true, false, false}, {"normalMap"}, {0, 1, 2, 3}});
    cases.push_back({"normal map without tangents", normal, {false, false, false}, {"normalMap"}, {0, 1, 3}});
    Material unlit;
    unlit.type = "unlit";
    unlit.normal.texture = 0;
    cases.push_back({"unlit with a normal map", unlit, {true, false, false}, {}, {0}});
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan}) {
        DeviceDesc desc = test::testDeviceDesc();
        desc.backend = backend;
        Device device = Device::create(desc);
        for (const Case& c : cases) {
            INFO(toString(backend) << ": " << c.what);
            const MaterialVariant v = selectVariant(c.material, c.traits, {}, 2);
            const Shader shader = device.loadShader(
                std::filesystem::path(FACET_SOURCE_DIR) / "shaders" / v.type->shader, v.defines);
            std::set<std::string> images;
            for (const SampledImage& s : shader.reflection().sampledImages) images.insert(s.name);
            std::set<uint32_t> inputs;
            for (const VertexInput& i : shader.reflection().vertexInputs) inputs.insert(i.location);
            CHECK(images == c.images);
            CHECK(inputs == c.inputs);
            CHECK((shader.reflection().findUniformBlock("Lighting") != nullptr) == v.type->lit);
            CHECK_FALSE(shader.reflection().pushConstants);
        }
    }
}

TEST_CASE("linear output skips the tone-mapping pass and holds the same HDR image", "[renderer-gpu][skip]") {
    const Scene scene = quadRow({-0.5f, 0.5f});
    for (Backend backend : {Backend::OpenGL, Backend::Vulkan})
        for (uint32_t msaa : {1u, 4u}) {
            INFO(toString(backend) << ", MSAA " << msaa);
            Harness h(backend);
            if (!h.device.capabilities().supportsSampleCount(Format::RGBA32_FLOAT, msaa)) continue;
            h.renderer.setScene(scene);
            RenderSettings settings;
            settings.msaa = msaa;
            settings.hdrFormat = Format::RGBA32_FLOAT;
            settings.toneMapper = ToneMapper::None;
            const FrameStats mapped = h.frame(orthographic(), settings);
            const std::vector<std::byte> hdr = h.renderer.hdrImage().read().bytes;
            Texture linear =
                h.device.createTexture({.format = Format::RGBA32_FLOAT,
                                        .width = 32,
                                        .height = 32,
                                        .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc,
                                        .name = "linear output"});
            CommandList commands = h.device.createCommandList("linear frame");
            const FrameStats direct = h.renderer.render(commands, linear, orthographic(), settings);
            h.device.submit(commands);
            CHECK(mapped.passes == 2);
            CHECK(direct.passes == 1);
            CHECK(linear.read().bytes == hdr);
            REQUIRE_THROWS_WITH(h.renderer.hdrImage(), Catch::Contains("linear output"));
            CHECK(h.device.stats().validationErrors + h.device.stats().validationWarnings == 0);
        }
}

#include "scene_rendering.hpp"

#include "facet/renderer/default_scene.hpp"
#include "test_context.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace facet::test {

RenderedScene renderScene(Backend backend, const renderer::Scene& scene, const renderer::View& view,
                          const renderer::RenderSettings& settings, uint32_t width, uint32_t height,
                          const renderer::Panorama* environment, const renderer::IblSettings& ibl) {
    DeviceDesc desc = testDeviceDesc();
    desc.backend = backend;
    Device device = Device::create(desc);
    RenderedScene result;
    {
        renderer::SceneRenderer sceneRenderer(device,
                                              std::filesystem::path(FACET_TEST_SOURCE_DIR) / "shaders");
        sceneRenderer.setScene(scene);
        if (environment) sceneRenderer.setEnvironment(*environment, ibl);
        Texture output =
            device.createTexture({.format = Format::RGBA8_SRGB,
                                  .width = width,
                                  .height = height,
                                  .usage = TextureUsage::RenderTarget | TextureUsage::TransferSrc,
                                  .name = "output"});
        CommandList commands = device.createCommandList("frame");
        sceneRenderer.render(commands, output, view, settings);
        device.submit(commands);
        result.output = output.read();
        result.hdr = sceneRenderer.hdrImage().read();
    }
    result.stats = device.stats();
    return result;
}

renderer::RenderSettings environmentOnlySettings() {
    renderer::RenderSettings s;
    s.msaa = 1;
    s.ambient = glm::vec3(0.0f);
    s.defaultLight = false;
    s.background = renderer::Background::Color;
    s.clearColor = glm::vec3(0.0f);
    s.hdrFormat = Format::RGBA32_FLOAT;
    return s;
}

renderer::Scene floorAndSpheres() {
    using namespace renderer;
    Scene s;
    Material floor;
    floor.name = "floor";
    floor.baseColorFactor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
    floor.metallicFactor = 0.0f;
    floor.roughnessFactor = 0.8f;
    Material ball = floor;
    ball.name = "ball";
    ball.baseColorFactor = glm::vec4(0.8f, 0.3f, 0.2f, 1.0f);
    ball.roughnessFactor = 0.5f;
    s.materials = {floor, ball};
    Primitive quad;
    quad.positions = {{-3, 0, 3}, {3, 0, 3}, {3, 0, -3}, {-3, 0, -3}};
    quad.normals.assign(4, {0, 1, 0});
    quad.indices = {0, 1, 2, 0, 2, 3};
    quad.material = 0;
    for (const glm::vec3& p : quad.positions) quad.bounds.add(p);
    Primitive sphere = makeSphere(0.5f, 48, 24);
    sphere.material = 1;
    Primitive small = makeSphere(0.3f, 32, 16);
    small.material = 1;
    s.meshes = {{"floor", {quad}}, {"sphere", {sphere}}, {"small sphere", {small}}};
    for (const auto& [mesh, at] : {std::pair{0, glm::vec3(0.0f)}, std::pair{1, glm::vec3(0, 0.5f, 0)},
                                   std::pair{2, glm::vec3(1.2f, 1.1f, -0.8f)}}) {
        Node n;
        n.mesh = mesh;
        n.translation = at;
        s.roots.push_back(int(s.nodes.size()));
        s.nodes.push_back(n);
    }
    s.touch();
    return s;
}

void addLight(renderer::Scene& scene, const renderer::Light& light, glm::vec3 position, glm::vec3 direction) {
    const glm::vec3 d = glm::normalize(direction);
    const glm::vec3 up = std::abs(d.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    renderer::Node n;
    n.matrix = glm::inverse(glm::lookAt(position, position + d, up)); // -Z along the direction
    n.light = int(scene.lights.size());
    scene.lights.push_back(light);
    scene.roots.push_back(int(scene.nodes.size()));
    scene.nodes.push_back(n);
    scene.touch();
}

size_t nonFiniteCount(const TextureData& data) {
    size_t bad = 0;
    for (const auto& p : toRGBA32F(data).pixels)
        for (float c : p) bad += !std::isfinite(c);
    return bad;
}

} // namespace facet::test

#include "drawstress.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>

namespace facet::bench {

DrawstressWorkload makeDrawstress(uint32_t draws, bool noFragments) {
    DrawstressWorkload w;
    w.draws = draws;
    w.noFragments = noFragments;
    // Six faces, four corners each; corners go counter-clockwise seen from outside, and the indices reverse
    // that.
    const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int f = 0; f < 6; ++f) {
        const glm::vec3 n = normals[f];
        const glm::vec3 u =
            std::abs(n.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::normalize(glm::cross(glm::vec3(0, 1, 0), n));
        const glm::vec3 v = glm::cross(n, u);
        const glm::vec2 uvs[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        const glm::vec3 corners[4] = {n - u - v, n + u - v, n + u + v, n - u + v};
        for (int c = 0; c < 4; ++c) {
            const glm::vec3 p = corners[c] * 0.05f;
            w.vertices.insert(w.vertices.end(), {p.x, p.y, p.z, uvs[c].x, uvs[c].y, 0.6f + 0.08f * float(f)});
        }
        const auto base = uint16_t(f * 4);
        w.indices.insert(w.indices.end(), {base, uint16_t(base + 2), uint16_t(base + 1), base,
                                           uint16_t(base + 3), uint16_t(base + 2)});
    }
    uint32_t state = 0x12345678u;
    auto next = [&] { // xorshift32
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        return float(state) / 4294967296.0f;
    };
    for (uint32_t i = 0; i < draws; ++i) {
        const float z = next() * 2.0f - 1.0f, phi = next() * 6.2831853f,
                    r = std::sqrt(std::max(0.0f, 1.0f - z * z));
        w.perDraw.emplace_back(r * std::cos(phi), r * std::sin(phi), z, 0.5f + 0.5f * next());
    }
    for (int t = 0; t < 3; ++t)
        for (int p = 0; p < 64; ++p)
            for (int c = 0; c < 4; ++c)
                w.textures[size_t(t)].push_back(
                    uint8_t(c == 3 || (p + p / 8) % 2 ? 255 : 60 + 60 * ((c + t) % 3)));
    return w;
}

glm::mat4 drawstressCamera(uint32_t frame) {
    const float angle = 0.01f * float(frame);
    const glm::mat4 view = glm::lookAt(glm::vec3(4.5f * std::cos(angle), 1.5f, 4.5f * std::sin(angle)),
                                       glm::vec3(0), glm::vec3(0, 1, 0));
    return glm::perspectiveRH_ZO(glm::radians(60.0f),
                                 float(DrawstressWorkload::kWidth) / float(DrawstressWorkload::kHeight),
                                 0.01f, 10.0f) *
           view;
}

DrawstressResult runDrawstressFacet(Backend backend, const DrawstressWorkload& w, uint32_t warmup,
                                    uint32_t frames, const std::filesystem::path& shaderDir) {
    DeviceDesc desc;
    desc.backend = backend;
    desc.validation = false;
    Device device = Device::create(desc);
    FrameClock clock(warmup, frames);
    std::vector<uint8_t> image;
    {
        const std::vector<ShaderDefine> defines =
            w.noFragments ? std::vector<ShaderDefine>{{"NO_FRAGMENTS"}} : std::vector<ShaderDefine>{};
        Shader shader = device.loadShader(shaderDir / "drawstress.glsl", defines);
        GraphicsPipelineDesc pd;
        pd.shader = &shader;
        pd.vertexLayout = {{{24, false}},
                           {{0, 0, VertexFormat::Float3, 0},
                            {1, 0, VertexFormat::Float2, 12},
                            {2, 0, VertexFormat::Float, 20}}};
        pd.cullMode = CullMode::Back;
        pd.frontFace = FrontFace::Clockwise;
        pd.depth = {.testEnable = true, .writeEnable = true, .compare = CompareOp::LessOrEqual};
        pd.colorFormats = {Format::RGBA8_UNORM};
        pd.depthFormat = Format::D32_FLOAT;
        pd.name = "drawstress";
        GraphicsPipeline pipeline = device.createGraphicsPipeline(pd);
        Buffer vertices = device.createBuffer({w.vertices.size() * 4, BufferUsage::Vertex, "cube vertices"},
                                              w.vertices.data());
        Buffer indices =
            device.createBuffer({w.indices.size() * 2, BufferUsage::Index, "cube indices"}, w.indices.data());
        Buffer camera = device.createBuffer({64, BufferUsage::Uniform, "camera"});
        std::vector<Texture> textures;
        for (const auto& t : w.textures) {
            textures.push_back(device.createTexture({.width = 8, .height = 8, .name = "drawstress texture"}));
            textures.back().upload(t.data(), t.size());
        }
        Sampler nearest = device.createSampler(
            {.minFilter = Filter::Nearest, .magFilter = Filter::Nearest, .mipFilter = MipFilter::None});
        const TextureUsage target = TextureUsage::RenderTarget | TextureUsage::TransferSrc;
        Texture color = device.createTexture({.width = DrawstressWorkload::kWidth,
                                              .height = DrawstressWorkload::kHeight,
                                              .usage = target,
                                              .name = "colour"});
        Texture depth = device.createTexture({.format = Format::D32_FLOAT,
                                              .width = DrawstressWorkload::kWidth,
                                              .height = DrawstressWorkload::kHeight,
                                              .usage = target,
                                              .name = "depth"});
        CommandList cmd = device.createCommandList("drawstress");
        while (clock.nextFrame()) {
            const uint32_t frame = clock.frame();
            const glm::mat4 vp = drawstressCamera(frame);
            camera.upload(&vp, sizeof vp);
            if (frame) cmd.reset();
            RenderPassDesc pass;
            pass.colors.push_back({.texture = &color, .clearColor = {0.1f, 0.1f, 0.1f, 1}});
            pass.depth = {.texture = &depth, .store = StoreOp::DontCare};
            cmd.beginRenderPass(pass);
            cmd.bindPipeline(pipeline);
            cmd.bindVertexBuffer(0, vertices);
            cmd.bindIndexBuffer(indices, IndexType::UInt16);
            cmd.bindUniformBuffer(0, 0, camera);
            for (uint32_t i = 0; i < w.draws; ++i) {
                if (i % 1000 == 0) cmd.bindTexture(0, 1, textures[(i / 1000) % 3], nearest);
                cmd.pushConstants(w.perDraw[i]);
                cmd.drawIndexed(36);
            }
            cmd.endRenderPass();
            device.submit(cmd);
            device.waitIdle();
        }
        const TextureData finalFrame = color.read();
        image.resize(finalFrame.bytes.size());
        std::memcpy(image.data(), finalFrame.bytes.data(), image.size());
    }
    return {clock.times(), std::move(image)};
}

double imageMismatch(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    if (a.size() != b.size() || a.empty()) return 1.0;
    size_t differing = 0;
    for (size_t p = 0; p < a.size(); p += 4)
        for (size_t c = 0; c < 4; ++c)
            if (std::abs(int(a[p + c]) - int(b[p + c])) > 1) {
                ++differing;
                break;
            }
    return double(differing) / double(a.size() / 4);
}

} // namespace facet::bench

#include "image_based_lighting.hpp"

#include "facet/error.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>

namespace facet::renderer::detail {
namespace {

constexpr uint32_t kGroupSize = 8; // the compute shaders' local size in x and y
constexpr uint32_t kLutSize = 128;
constexpr uint32_t kLutSamples = 512;
// The specular cube stops at 4 texels a side: below, a face is too coarse for any lobe.
constexpr uint32_t kSmallestSpecularLevel = 4;
constexpr uint32_t kHarmonicsFace = 64; // the largest cube mip the spherical-harmonic projection reads
// The brute-force integration samples the environment from a grid of at most this many cells.
constexpr uint32_t kDistributionWidth = 256, kDistributionHeight = 128;

uint32_t groups(uint32_t size) {
    return (size + kGroupSize - 1) / kGroupSize;
}

// The panorama as a probability distribution over a grid of cells for the brute-force integration's
// environment sampling: a cell's probability is its share of the radiance times sin(theta) (the solid angle
// of its texels), as marginal (rows) and conditional (within a row) cumulative sums, laid out as
// scene_lighting.glsl reads them. An all-black panorama is sampled by solid angle alone.
std::vector<float> environmentDistribution(const Panorama& p, uint32_t width, uint32_t height) {
    std::vector<double> weights(size_t(width) * height, 0.0);
    double total = 0;
    for (int pass = 0; pass < 2 && total <= 0; ++pass)
        for (uint32_t y = 0; y < p.height; ++y) {
            const double sinTheta = std::sin(3.14159265358979 * (y + 0.5) / p.height);
            double* row = &weights[size_t(y * height / p.height) * width];
            for (uint32_t x = 0; x < p.width; ++x) {
                const glm::vec3 c = p.at(x, y);
                const double w = (pass == 0 ? 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b : 1.0) * sinTheta;
                row[x * width / p.width] += w;
                total += w;
            }
        }
    std::vector<float> cdf(size_t(height + 1) + size_t(height) * (width + 1));
    float* marginal = cdf.data();
    double rows = 0;
    for (uint32_t y = 0; y < height; ++y) {
        float* conditional = cdf.data() + (height + 1) + size_t(y) * (width + 1);
        double sum = 0;
        for (uint32_t x = 0; x < width; ++x) sum += weights[size_t(y) * width + x];
        double running = 0;
        for (uint32_t x = 0; x < width; ++x) {
            conditional[x] = sum > 0 ? float(running / sum) : float(x) / float(width);
            running += weights[size_t(y) * width + x];
        }
        conditional[width] = 1.0f;
        marginal[y] = float(rows / total);
        rows += sum;
    }
    marginal[height] = 1.0f;
    return cdf;
}

uint64_t fnv1a(uint64_t hash, const void* data, size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 1099511628211ull;
    return hash;
}

uint64_t contentKey(const Panorama& p, const IblSettings& s) {
    uint64_t h = 14695981039346656037ull;
    h = fnv1a(h, &p.width, sizeof p.width);
    h = fnv1a(h, &p.height, sizeof p.height);
    h = fnv1a(h, p.texels.data(), p.texels.size() * sizeof(glm::vec4));
    const uint32_t fields[] = {s.cubeSize,    s.specularSize,   s.specularSamples,
                               s.diffuseSize, s.diffuseSamples, uint32_t(s.diffuse)};
    return fnv1a(h, fields, sizeof fields);
}

void requirePowerOfTwo(uint32_t size, const char* what) {
    if (size < kSmallestSpecularLevel || size > 4096 || !std::has_single_bit(size))
        fail(ErrorCode::InvalidArgument, std::string("IblSettings::") + what + " is " + std::to_string(size) +
                                             "; it must be a power of two from 4 to 4096");
}

Texture makeCube(Device& device, uint32_t size, uint32_t levels, const char* name) {
    return device.createTexture({.type = TextureType::Cube,
                                 .format = Format::RGBA16_FLOAT,
                                 .width = size,
                                 .height = size,
                                 .layers = 6,
                                 .mipLevels = levels,
                                 .usage = TextureUsage::Sampled | TextureUsage::Storage |
                                          TextureUsage::TransferSrc | TextureUsage::TransferDst,
                                 .name = name});
}

} // namespace

ImageBasedLighting::ImageBasedLighting(Device& device, std::filesystem::path shaderDir)
    : device_(device), shaderDir_(shaderDir) {
    std::vector<Shader> shaders = device.loadShaders({{shaderDir / "ibl_panorama_to_cube.glsl", {}},
                                                      {shaderDir / "ibl_prefilter_specular.glsl", {}},
                                                      {shaderDir / "ibl_irradiance.glsl", {}},
                                                      {shaderDir / "ibl_brdf_lut.glsl", {}},
                                                      {shaderDir / "ibl_sh_project.glsl", {}},
                                                      {shaderDir / "ibl_sh_irradiance.glsl", {}},
                                                      {shaderDir / "ibl_downsample.glsl", {}}});
    toCube_ = device.createComputePipeline({&shaders[0], "panorama to cube"});
    prefilter_ = device.createComputePipeline({&shaders[1], "specular prefilter"});
    irradiance_ = device.createComputePipeline({&shaders[2], "diffuse irradiance"});
    lut_ = device.createComputePipeline({&shaders[3], "split-sum BRDF table"});
    harmonics_ = device.createComputePipeline({&shaders[4], "spherical-harmonic projection"});
    harmonicIrradiance_ = device.createComputePipeline({&shaders[5], "irradiance from spherical harmonics"});
    downsample_ = device.createComputePipeline({&shaders[6], "cube downsample"});
    harmonicCoefficients_ =
        device.createBuffer({9 * sizeof(glm::vec4), BufferUsage::Storage, "spherical-harmonic coefficients"});
    panoramaSampler_ = device.createSampler({.mipFilter = MipFilter::None,
                                             .wrapU = WrapMode::Repeat,
                                             .wrapV = WrapMode::ClampToEdge,
                                             .name = "panorama"});
    cubeSampler_ = device.createSampler({.wrapU = WrapMode::ClampToEdge,
                                         .wrapV = WrapMode::ClampToEdge,
                                         .wrapW = WrapMode::ClampToEdge,
                                         .name = "environment cube"});
    lutSampler_ = device.createSampler({.mipFilter = MipFilter::None,
                                        .wrapU = WrapMode::ClampToEdge,
                                        .wrapV = WrapMode::ClampToEdge,
                                        .name = "BRDF table"});
    brdfLut_ = device.createTexture(
        {.format = Format::RGBA16_FLOAT,
         .width = kLutSize,
         .height = kLutSize,
         .usage = TextureUsage::Sampled | TextureUsage::Storage | TextureUsage::TransferSrc,
         .name = "split-sum BRDF table"});
    CommandList commands = device.createCommandList("split-sum BRDF table");
    makeBrdfLut(commands);
    device.submit(commands);
}

void ImageBasedLighting::makeBrdfLut(CommandList& commands) {
    commands.bindComputePipeline(lut_);
    commands.bindStorageTexture("lut", brdfLut_);
    const uint32_t params[] = {kLutSize, kLutSamples};
    commands.pushConstants(params, sizeof params);
    commands.dispatch(groups(kLutSize), groups(kLutSize));
}

bool ImageBasedLighting::set(const Panorama& panorama, const IblSettings& settings) {
    if (panorama.width == 0 || panorama.height == 0 ||
        panorama.texels.size() != size_t(panorama.width) * panorama.height)
        fail(ErrorCode::InvalidArgument,
             "panorama '" + panorama.name + "' has " + std::to_string(panorama.texels.size()) +
                 " texels for " + std::to_string(panorama.width) + "x" + std::to_string(panorama.height));
    for (size_t i = 0; i < panorama.texels.size(); ++i)
        for (int c = 0; c < 3; ++c)
            if (!std::isfinite(panorama.texels[i][c]) || panorama.texels[i][c] < 0.0f)
                fail(ErrorCode::InvalidArgument,
                     "panorama '" + panorama.name + "' has a negative or non-finite texel at (" +
                         std::to_string(i % panorama.width) + ", " + std::to_string(i / panorama.width) +
                         "); loadPanorama replaces them");
    const uint32_t cubeSize = settings.cubeSize
                                  ? settings.cubeSize
                                  : std::clamp(std::bit_ceil(std::max(panorama.width / 4, 1u)), 16u, 512u);
    requirePowerOfTwo(cubeSize, "cubeSize");
    requirePowerOfTwo(settings.specularSize, "specularSize");
    requirePowerOfTwo(settings.diffuseSize, "diffuseSize");
    if (settings.specularSamples == 0 || settings.diffuseSamples == 0)
        fail(ErrorCode::InvalidArgument, "IblSettings: sample counts must be at least 1");
    const uint64_t key = contentKey(panorama, settings);
    if (key == key_ && environment_.valid()) return false;

    const auto start = std::chrono::steady_clock::now();
    panorama_ = device_.createTexture({.format = Format::RGBA32_FLOAT,
                                       .width = panorama.width,
                                       .height = panorama.height,
                                       .usage = TextureUsage::Sampled | TextureUsage::TransferDst,
                                       .name = "panorama " + panorama.name});
    panorama_.upload(panorama.texels.data(), panorama.texels.size() * sizeof(glm::vec4));
    environment_ = makeCube(device_, cubeSize, fullMipCount(cubeSize, cubeSize), "environment cube");
    const uint32_t specularLevels =
        uint32_t(std::countr_zero(settings.specularSize / kSmallestSpecularLevel)) + 1;
    specular_ = makeCube(device_, settings.specularSize, specularLevels, "specular environment");
    diffuse_ = makeCube(device_, settings.diffuseSize, 1, "diffuse environment");

    CommandList commands = device_.createCommandList("environment prefiltering");
    commands.pushDebugGroup("panorama to cube");
    commands.bindComputePipeline(toCube_);
    commands.bindTexture("panorama", panorama_, panoramaSampler_);
    commands.bindStorageTexture("cube", environment_);
    commands.pushConstants(cubeSize);
    commands.dispatch(groups(cubeSize), groups(cubeSize), 6);
    commands.popDebugGroup();
    commands.pushDebugGroup("environment cube mips");
    commands.bindComputePipeline(downsample_);
    for (uint32_t level = 1; level < environment_.desc().mipLevels; ++level) {
        commands.bindStorageTexture("source", environment_, level - 1);
        commands.bindStorageTexture("target", environment_, level);
        commands.pushConstants(mipExtent(cubeSize, level));
        commands.dispatch(groups(mipExtent(cubeSize, level)), groups(mipExtent(cubeSize, level)), 6);
    }
    commands.popDebugGroup();

    specularSamples_ = settings.specularSamples;
    sheen_ = Texture();
    commands.pushDebugGroup("specular prefilter");
    prefilter(commands, prefilter_, specular_);
    commands.popDebugGroup();

    commands.pushDebugGroup("diffuse irradiance");
    if (settings.diffuse == DiffuseIrradiance::SphericalHarmonics) {
        projectHarmonics(commands, cubeSize, settings.diffuseSize);
    } else {
        commands.bindComputePipeline(irradiance_);
        commands.bindTexture("source", environment_, cubeSampler_);
        commands.bindStorageTexture("target", diffuse_);
        const uint32_t params[] = {settings.diffuseSize, settings.diffuseSamples, cubeSize};
        commands.pushConstants(params, sizeof params);
        commands.dispatch(groups(settings.diffuseSize), groups(settings.diffuseSize), 6);
    }
    commands.popDebugGroup();
    device_.submit(commands);
    distributionWidth_ = std::min(panorama.width, kDistributionWidth);
    distributionHeight_ = std::min(panorama.height, kDistributionHeight);
    const std::vector<float> cdf = environmentDistribution(panorama, distributionWidth_, distributionHeight_);
    distribution_ = device_.createBuffer(
        {cdf.size() * sizeof(float), BufferUsage::Storage, "environment distribution"}, cdf.data());
    device_.waitIdle();
    prefilterMs_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    key_ = key;
    return true;
}

void ImageBasedLighting::prefilter(CommandList& commands, const ComputePipeline& pipeline, Texture& target) {
    const uint32_t levels = target.desc().mipLevels;
    commands.bindComputePipeline(pipeline);
    commands.bindTexture("source", environment_, cubeSampler_);
    for (uint32_t level = 0; level < levels; ++level) {
        struct {
            uint32_t size, sampleCount, sourceSize;
            float roughness;
        } params{mipExtent(target.width(), level), specularSamples_, environment_.width(),
                 float(level) / float(std::max(levels - 1, 1u))};
        commands.bindStorageTexture("target", target, level);
        commands.pushConstants(params);
        commands.dispatch(groups(params.size), groups(params.size), 6);
    }
}

const Texture& ImageBasedLighting::sheen() {
    if (sheen_.valid()) return sheen_;
    if (!charlie_) {
        std::vector<Shader> shaders =
            device_.loadShaders({{shaderDir_ / "ibl_prefilter_specular.glsl", {{"CHARLIE"}}}});
        charlie_ = device_.createComputePipeline({&shaders[0], "sheen prefilter"});
    }
    sheen_ = makeCube(device_, specular_.width(), specular_.desc().mipLevels, "sheen environment");
    CommandList commands = device_.createCommandList("sheen prefiltering");
    prefilter(commands, *charlie_, sheen_);
    device_.submit(commands);
    device_.waitIdle();
    return sheen_;
}

void ImageBasedLighting::projectHarmonics(CommandList& commands, uint32_t cubeSize, uint32_t diffuseSize) {
    // A mip of at most 64 texels a side: bands 0-2 vary too slowly for more to matter.
    const uint32_t lod =
        cubeSize > kHarmonicsFace ? uint32_t(std::countr_zero(cubeSize / kHarmonicsFace)) : 0;
    struct {
        uint32_t size;
        float lod;
    } project{mipExtent(cubeSize, lod), float(lod)};
    commands.bindComputePipeline(harmonics_);
    commands.bindTexture("source", environment_, cubeSampler_);
    commands.bindStorageBuffer("sh", harmonicCoefficients_);
    commands.pushConstants(project);
    commands.dispatch(1);
    commands.bindComputePipeline(harmonicIrradiance_);
    commands.bindStorageBuffer("sh", harmonicCoefficients_);
    commands.bindStorageTexture("target", diffuse_);
    commands.pushConstants(diffuseSize);
    commands.dispatch(groups(diffuseSize), groups(diffuseSize), 6);
}

} // namespace facet::renderer::detail

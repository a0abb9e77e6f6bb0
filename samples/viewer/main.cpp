// facet-viewer: glTF 2.0 models (or a built-in scene) through Facet's PBR forward renderer.
//   facet-viewer [FILE.gltf|FILE.glb] [--backend NAME] [--msaa N] [--size WxH] [--tonemap none|neutral|aces]
//                [--exposure E] [--camera INDEX] [--headless] [--frames N] [--seconds S] [--out FILE.png]
//                [--environment FILE|default|none] [--env-intensity K] [--env-rotation DEGREES]
//                [--background environment|blurred|color] [--clear-color R,G,B] [--ambient K]
//                [--shadows on|off] [--shadow-size N] [--cascades N] [--shadow-filter R] [--show-cascades]
//                [--ibl split-sum|brute-force] [--ibl-samples N] [--irradiance cube|sh9]
//                [--animation N|none|all] [--time SECONDS] [--variant NAME]
// Without a display (or with --headless or --out) it renders to a PNG and prints its path.
#include "facet/facet.hpp"
#include "facet/renderer/animator.hpp"
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/environment.hpp"
#include "facet/renderer/gltf_loader.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "facet/window.hpp"
#include "sample_support.hpp"

#include <GLFW/glfw3.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

struct Options {
    std::string file;
    facet::Backend backend = facet::Backend::OpenGL;
    facet::renderer::RenderSettings settings;
    facet::renderer::IblSettings ibl;
    uint32_t width = 1280, height = 720;
    int camera = -1;
    bool headless = false;
    int frames = 0;
    double seconds = 0;          // windowed: quit after this long (0: when the window closes)
    uint32_t framesInFlight = 2; // windowed: command lists the GPU may still be running when the next records
    std::string out = "facet-viewer.png";
    std::string environment = "default"; // a panorama file, "default" (the built-in sky) or "none"
    std::string animation = "0";         // an index, "none" or "all"; 0 plays nothing in a file without any
    std::optional<double> time;          // headless: the animation's time in seconds (0 when not given)
    std::string variant;                 // a KHR_materials_variants name; empty: the file's own materials
};

glm::vec3 parseColor(const std::string& flag, const std::string& value) {
    glm::vec3 c;
    char end = 0;
    if (std::sscanf(value.c_str(), "%f,%f,%f%c", &c.r, &c.g, &c.b, &end) != 3 || c.r < 0 || c.g < 0 ||
        c.b < 0)
        facet::fail(facet::ErrorCode::InvalidArgument,
                    flag + " takes three non-negative linear values R,G,B, not '" + value + "'");
    return c;
}

bool parseOnOff(const std::string& flag, const std::string& value) {
    if (value == "on") return true;
    if (value == "off") return false;
    facet::fail(facet::ErrorCode::InvalidArgument, flag + " takes on or off, not '" + value + "'");
}

Options parse(int argc, char** argv) {
    Options o;
    std::optional<float> ambient;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) facet::fail(facet::ErrorCode::InvalidArgument, arg + " needs a value");
            return argv[++i];
        };
        if (arg == "--backend")
            o.backend = facet::parseBackend(value());
        else if (arg == "--msaa")
            o.settings.msaa = facet::samples::parseCount(arg, value());
        else if (arg == "--size") {
            const facet::samples::Size size = facet::samples::parseSize(value());
            o.width = size.width, o.height = size.height;
        } else if (arg == "--tonemap")
            o.settings.toneMapper = facet::renderer::parseToneMapper(value());
        else if (arg == "--exposure")
            o.settings.exposure = static_cast<float>(facet::samples::parseReal(arg, value()));
        else if (arg == "--camera")
            o.camera = static_cast<int>(facet::samples::parseCount(arg, value()));
        else if (arg == "--headless")
            o.headless = true;
        else if (arg == "--frames")
            o.frames = static_cast<int>(facet::samples::parseCount(arg, value()));
        else if (arg == "--seconds")
            o.seconds = facet::samples::parseReal(arg, value());
        else if (arg == "--frames-in-flight")
            o.framesInFlight = facet::samples::parseCount(arg, value());
        else if (arg == "--out")
            o.out = value(), o.headless = true;
        else if (arg == "--environment")
            o.environment = value();
        else if (arg == "--env-intensity")
            o.settings.environmentIntensity = static_cast<float>(facet::samples::parseReal(arg, value()));
        else if (arg == "--env-rotation")
            o.settings.environmentRotation = static_cast<float>(facet::samples::parseReal(arg, value()));
        else if (arg == "--background")
            o.settings.background = facet::renderer::parseBackground(value());
        else if (arg == "--clear-color")
            o.settings.clearColor = parseColor(arg, value());
        else if (arg == "--ambient")
            ambient = static_cast<float>(facet::samples::parseReal(arg, value()));
        else if (arg == "--shadows")
            o.settings.shadows = parseOnOff(arg, value());
        else if (arg == "--shadow-size")
            o.settings.shadow.mapSize = facet::samples::parseCount(arg, value());
        else if (arg == "--cascades")
            o.settings.shadow.cascades = facet::samples::parseCount(arg, value());
        else if (arg == "--shadow-filter")
            o.settings.shadow.filterRadius = facet::samples::parseCount(arg, value());
        else if (arg == "--show-cascades")
            o.settings.shadow.showCascades = true;
        else if (arg == "--ibl")
            o.settings.iblIntegration = facet::renderer::parseIblIntegration(value());
        else if (arg == "--ibl-samples")
            o.settings.bruteForceSamples = facet::samples::parseCount(arg, value());
        else if (arg == "--irradiance")
            o.ibl.diffuse = facet::renderer::parseDiffuseIrradiance(value());
        else if (arg == "--animation")
            o.animation = value();
        else if (arg == "--time")
            o.time = facet::samples::parseReal(arg, value());
        else if (arg == "--variant")
            o.variant = value();
        else if (arg == "--help" || arg == "-h") {
            std::printf(
                "usage: facet-viewer [FILE.gltf|FILE.glb] [--backend opengl|vulkan] [--msaa N] [--size WxH]\n"
                "                    [--tonemap none|neutral|aces] [--exposure E] [--camera INDEX] "
                "[--headless]\n"
                "                    [--frames N] [--seconds S] [--frames-in-flight 1-4] [--out FILE.png]\n"
                "                    [--environment FILE.hdr|FILE.exr|default|none] [--env-intensity K]\n"
                "                    [--env-rotation DEGREES] [--background environment|blurred|color]\n"
                "                    [--clear-color R,G,B] [--ambient K] [--shadows on|off]\n"
                "                    [--shadow-size N] [--cascades 1-4] [--shadow-filter 0-4] "
                "[--show-cascades]\n"
                "                    [--ibl split-sum|brute-force] [--ibl-samples N] [--irradiance "
                "cube|sh9]\n"
                "                    [--animation N|none|all] [--time SECONDS] [--variant NAME]\n");
            std::exit(0);
        } else if (!arg.empty() && arg[0] == '-')
            facet::fail(facet::ErrorCode::InvalidArgument, "unknown option '" + arg + "' (see --help)");
        else
            o.file = arg;
    }
    if (!o.headless && !facet::Window::displayAvailable()) o.headless = true;
    // The flat ambient term stands in for an environment: with one, it is off unless asked for.
    o.settings.ambient = glm::vec3(ambient.value_or(o.environment == "none" ? 0.08f : 0.0f));
    return o;
}

facet::renderer::Scene loadScene(const Options& o) {
    facet::renderer::Scene scene;
    if (o.file.empty()) {
        scene = facet::renderer::makeDefaultScene();
    } else {
        facet::renderer::GltfLoadResult loaded = facet::renderer::loadGltf(o.file);
        for (const std::string& w : loaded.warnings) facet::log(facet::LogLevel::Warning, w);
        scene = std::move(loaded.scene);
    }
    if (!o.variant.empty()) {
        try {
            facet::renderer::selectMaterialVariant(scene, o.variant);
        } catch (const facet::Error& e) {
            facet::fail(e.code(),
                        "--variant: " + (o.file.empty() ? std::string("the default scene") : o.file) + ": " +
                            e.what());
        }
    }
    return scene;
}

// The animation the options choose, played at `seconds`: all of them, one, or none.
class Playback {
public:
    Playback(facet::renderer::Scene& scene, const Options& o) : animator_(scene) {
        const size_t count = scene.animations.size();
        if (o.animation == "none" || (o.animation == "0" && count == 0)) return;
        if (o.animation == "all") {
            all_ = count > 0;
            return;
        }
        const uint32_t index = facet::samples::parseCount("--animation", o.animation);
        if (index >= count)
            facet::fail(facet::ErrorCode::InvalidArgument,
                        "--animation " + o.animation + ": " +
                            (o.file.empty() ? "the default scene" : o.file) + " has " +
                            std::to_string(count) + " animation(s)");
        index_ = index;
    }
    bool playing() const { return all_ || index_.has_value(); }

    void apply(facet::renderer::Scene& scene, double seconds) {
        if (all_) {
            animator_.applyAll(scene, float(seconds));
        } else if (index_) {
            const float duration = scene.animations[*index_].duration;
            animator_.apply(scene, *index_, duration > 0 ? std::fmod(float(seconds), duration) : 0.0f);
        }
    }

    // The scene's bounds over the whole animation, so that the framing camera stays where it is while it
    // plays; the scene is left at `seconds`.
    facet::renderer::Bounds bounds(facet::renderer::Scene& scene, double seconds) {
        facet::renderer::Bounds all = scene.worldBounds();
        if (!playing()) return all;
        float longest = 0;
        for (const facet::renderer::Animation& a : scene.animations) longest = std::max(longest, a.duration);
        constexpr int kSamples = 64;
        for (int i = 0; i <= kSamples; ++i) {
            apply(scene, longest * float(i) / kSamples);
            all.add(scene.worldBounds());
        }
        apply(scene, seconds);
        return all;
    }

private:
    facet::renderer::Animator animator_;
    std::optional<size_t> index_;
    bool all_ = false;
};

// Lights the renderer by the environment the options name.
void applyEnvironment(facet::renderer::SceneRenderer& renderer, const Options& o) {
    if (o.environment == "none") return;
    facet::renderer::Panorama panorama;
    if (o.environment == "default") {
        panorama = facet::renderer::defaultSky();
    } else {
        facet::renderer::PanoramaLoad loaded = facet::renderer::loadPanorama(o.environment);
        for (const std::string& w : loaded.warnings) facet::log(facet::LogLevel::Warning, w);
        panorama = std::move(loaded.panorama);
    }
    renderer.setEnvironment(panorama, o.ibl);
    std::printf("facet-viewer: environment %s (%ux%u) prefiltered in %.1f ms\n", panorama.name.c_str(),
                panorama.width, panorama.height, renderer.environmentPrefilterMs());
}

facet::renderer::View viewFor(const facet::renderer::Scene& scene, const facet::renderer::Bounds& framed,
                              const Options& o, float aspect, float yaw, float pitch, float zoom) {
    if (o.camera >= 0) return facet::renderer::sceneCameraView(scene, o.camera, aspect);
    return facet::renderer::frameBounds(framed, aspect, yaw, pitch, zoom);
}

// What the renderer skipped, in the last frame.
void printCounters(const facet::renderer::FrameStats& s) {
    std::printf(
        "facet-viewer: %u of %u primitives drawn (%u culled) in %u draws, %u of %u binds issued, %llu "
        "bytes uploaded\n",
        s.instances, s.submitted, s.culled, s.draws, s.bindsIssued, s.bindsRequested,
        static_cast<unsigned long long>(s.bytesUploaded));
    if (s.shadowLayers)
        std::printf(
            "facet-viewer: %u shadow-map layers (%u kept from the last frame), %u caster instances in %u "
            "draws\n",
            s.shadowLayers, s.shadowLayersKept, s.shadowCasters, s.shadowDraws);
}

int runHeadless(const Options& o) {
    const auto launched = Clock::now();
    facet::DeviceDesc desc;
    desc.backend = o.backend;
    facet::Device device = facet::Device::create(desc);
    const double deviceMs = msSince(launched);
    const auto start = Clock::now();
    facet::renderer::Scene scene = loadScene(o);
    Playback playback(scene, o);
    const facet::renderer::Bounds framed = playback.bounds(scene, o.time.value_or(0.0));
    const double loadMs = msSince(start);
    const auto uploadStart = Clock::now();
    facet::renderer::SceneRenderer renderer(device);
    renderer.setScene(scene);
    const double uploadMs = msSince(uploadStart);
    // The whole of setEnvironment: the first call also makes the lighting's compute pipelines and BRDF table.
    const auto environmentStart = Clock::now();
    applyEnvironment(renderer, o);
    const double environmentMs = msSince(environmentStart);
    const facet::DeviceStats beforeFrame = device.stats();
    facet::Texture target =
        device.createTexture({.format = facet::Format::RGBA8_SRGB,
                              .width = o.width,
                              .height = o.height,
                              .usage = facet::TextureUsage::RenderTarget | facet::TextureUsage::TransferSrc,
                              .name = "viewer output"});
    const facet::renderer::View view =
        viewFor(scene, framed, o, float(o.width) / float(o.height), 0.3f, 0.3f, 0.75f);
    facet::CommandList commands = device.createCommandList("frame");
    facet::renderer::FrameStats stats;
    double frameMs = 0;
    for (int frame = 0; frame < std::max(o.frames, 1); ++frame) {
        const auto t = Clock::now();
        if (frame) commands.reset();
        stats = renderer.render(commands, target, view, o.settings);
        device.submit(commands);
        device.waitIdle();
        frameMs = msSince(t);
        if (frame == 0) {
            // Where the time to the first frame went: what the first frame spent making shaders (Facet's
            // compiler, or its cache, and the driver's compiler) and pipelines, and the rest of it.
            const facet::DeviceStats s = device.stats();
            const double compile = s.shaderCompileMs - beforeFrame.shaderCompileMs,
                         driver = s.shaderCreateMs - beforeFrame.shaderCreateMs,
                         pipelines = s.pipelineCreateMs - beforeFrame.pipelineCreateMs;
            std::printf(
                "facet-viewer: first frame %.1f ms after launch: device %.1f, load %.1f, upload %.1f, "
                "environment %.1f, shaders %.1f (compiler %.1f, driver %.1f), pipelines %.1f, draw %.1f\n",
                msSince(launched), deviceMs, loadMs, uploadMs, environmentMs, compile + driver, compile,
                driver, pipelines, frameMs - compile - driver - pipelines);
        }
    }
    facet::writePng(o.out, target.read());
    std::printf("facet-viewer: %s, %s, %ux%u, MSAA %ux: load %.1f ms, frame %.2f ms, %u lights\n",
                o.file.empty() ? "default scene" : o.file.c_str(), facet::toString(o.backend), o.width,
                o.height, o.settings.msaa, loadMs + uploadMs, frameMs, stats.lights);
    printCounters(stats);
    std::printf("facet-viewer: wrote %s\n", std::filesystem::absolute(o.out).c_str());
    return 0;
}

struct OrbitInput {
    float yaw = 0.3f, pitch = 0.3f, zoom = 0.75f;
    glm::vec2 pan{0.0f}; // in view space, as a fraction of the framing distance
    double lastX = 0, lastY = 0;
    bool dragging = false;
    bool redraw = true; // the view or the window changed since the last frame
};

int runWindowed(const Options& o) {
    facet::Window window(
        {.backend = o.backend, .width = o.width, .height = o.height, .title = "facet-viewer"});
    facet::DeviceDesc desc;
    desc.backend = o.backend;
    desc.window = window.handle();
    facet::Device device = facet::Device::create(desc);
    const auto start = Clock::now();
    facet::renderer::Scene scene = loadScene(o);
    Playback playback(scene, o);
    const facet::renderer::Bounds framed = playback.bounds(scene, 0.0);
    facet::renderer::SceneRenderer renderer(device);
    renderer.setScene(scene);
    applyEnvironment(renderer, o);
    std::printf("facet-viewer: loaded %s in %.1f ms\n", o.file.empty() ? "the default scene" : o.file.c_str(),
                msSince(start));

    OrbitInput input;
    glfwSetWindowUserPointer(window.handle(), &input);
    glfwSetScrollCallback(window.handle(), [](GLFWwindow* w, double, double dy) {
        auto* in = static_cast<OrbitInput*>(glfwGetWindowUserPointer(w));
        in->zoom = std::clamp(in->zoom * float(std::pow(0.9, dy)), 0.05f, 20.0f);
        in->redraw = true;
    });
    glfwSetFramebufferSizeCallback(window.handle(), [](GLFWwindow* w, int, int) {
        static_cast<OrbitInput*>(glfwGetWindowUserPointer(w))->redraw = true;
    });
    glfwSetWindowRefreshCallback(window.handle(), [](GLFWwindow* w) {
        static_cast<OrbitInput*>(glfwGetWindowUserPointer(w))->redraw = true;
    });
    facet::FramesInFlight frameLists(device, o.framesInFlight);
    int frames = 0;
    auto reportAt = Clock::now(), lastDraw = Clock::now();
    // On demand: with nothing changed the loop sleeps in the event queue and draws nothing (a playing
    // animation changes every frame). --frames N draws N frames back to back instead, and --seconds S quits
    // after S seconds.
    const auto launched = Clock::now();
    int idleReported = 0;
    while (!window.shouldClose() && (o.frames == 0 || frames < o.frames)) {
        if (o.seconds > 0 && msSince(launched) > o.seconds * 1000.0) break;
        if (playback.playing()) input.redraw = true;
        if (o.frames == 0 && !input.redraw)
            window.waitEvents(0.25);
        else
            window.pollEvents();
        double x, y;
        glfwGetCursorPos(window.handle(), &x, &y);
        const bool orbit = glfwGetMouseButton(window.handle(), GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
        const bool pan = glfwGetMouseButton(window.handle(), GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
                         glfwGetMouseButton(window.handle(), GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
        if (orbit && input.dragging) {
            input.yaw -= float(x - input.lastX) * 0.01f;
            input.pitch = std::clamp(input.pitch + float(y - input.lastY) * 0.01f, -1.5f, 1.5f);
        }
        if (pan && input.dragging)
            input.pan += glm::vec2(float(x - input.lastX), float(input.lastY - y)) * 0.002f * input.zoom;
        if ((orbit || pan) && input.dragging && (x != input.lastX || y != input.lastY)) input.redraw = true;
        input.dragging = orbit || pan;
        input.lastX = x, input.lastY = y;
        if (o.frames == 0 && !input.redraw) {
            if (frames != idleReported && msSince(lastDraw) > 1000) {
                std::printf("facet-viewer: idle after %d frames: nothing changed, nothing drawn\n", frames);
                std::fflush(stdout);
                idleReported = frames;
            }
            continue;
        }
        input.redraw = false;
        const auto t = Clock::now();
        playback.apply(scene, msSince(launched) / 1000.0);
        facet::Texture& target = device.acquireSwapchainTexture();
        facet::CommandList& commands = frameLists.next();
        facet::renderer::View view = viewFor(scene, framed, o, float(target.width()) / float(target.height()),
                                             input.yaw, input.pitch, input.zoom);
        // Panning slides the camera in its own plane, by a share of its distance to the framed centre.
        const float distance = glm::length(framed.center() - view.position);
        view.view = glm::translate(glm::mat4(1.0f), -glm::vec3(input.pan * distance, 0.0f)) * view.view;
        view.position = glm::vec3(glm::inverse(view.view)[3]);
        const facet::renderer::FrameStats stats = renderer.render(commands, target, view, o.settings);
        device.submit(commands);
        device.present();
        ++frames;
        if (msSince(reportAt) > 2000 || frames == 1) {
            std::printf("facet-viewer: frame %.2f ms\n", msSince(t));
            printCounters(stats);
            std::fflush(stdout);
            reportAt = Clock::now();
        }
        lastDraw = Clock::now();
    }
    std::printf("facet-viewer: drew %d frames in %.1f s (%.2f ms a frame, %u in flight)\n", frames,
                msSince(launched) / 1000.0, frames ? msSince(launched) / frames : 0.0, frameLists.count());
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        const Options options = parse(argc, argv);
        return options.headless ? runHeadless(options) : runWindowed(options);
    } catch (const facet::Error& e) {
        std::fprintf(stderr, "facet-viewer: %s\n", e.what());
        return 1;
    }
}

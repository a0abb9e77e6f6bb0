// facet-viewer: glTF 2.0 models (or a built-in scene) through Facet's PBR forward renderer, in a window with
// a panel (Dear ImGui drawn through Facet) or headless into a PNG. `facet-viewer --help` lists the options.
#include "facet/facet.hpp"
#include "facet/renderer/animator.hpp"
#include "facet/renderer/default_scene.hpp"
#include "facet/renderer/environment.hpp"
#include "facet/renderer/gltf_loader.hpp"
#include "facet/renderer/scene_renderer.hpp"
#include "facet/window.hpp"
#include "sample_support.hpp"
#include "viewer_options.hpp"
#if FACET_VIEWER_HAS_UI
#include "facet/ui/imgui_renderer.hpp"
#include "viewer_panel.hpp"

#include <backends/imgui_impl_glfw.h>
#include <imgui.h>
#endif

#include <GLFW/glfw3.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace {

using viewer::Options;
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

std::string sceneName(const std::string& file) {
    return file.empty() ? "the default scene" : file;
}

facet::renderer::Scene loadScene(const std::string& file, const std::string& variant) {
    facet::renderer::Scene scene;
    if (file.empty()) {
        scene = facet::renderer::makeDefaultScene();
    } else {
        facet::renderer::GltfLoadResult loaded = facet::renderer::loadGltf(file);
        for (const std::string& w : loaded.warnings) facet::log(facet::LogLevel::Warning, w);
        scene = std::move(loaded.scene);
    }
    if (!variant.empty()) {
        try {
            facet::renderer::selectMaterialVariant(scene, variant);
        } catch (const facet::Error& e) {
            facet::fail(e.code(), "--variant: " + sceneName(file) + ": " + e.what());
        }
    }
    return scene;
}

// The animation chosen by name ("none", "all" or an index), played at a time in seconds.
class Playback {
public:
    Playback(facet::renderer::Scene& scene, const std::string& animation, const std::string& file)
        : animator_(scene) {
        const size_t count = scene.animations.size();
        if (animation == "none" || (animation == "0" && count == 0)) return;
        if (animation == "all") {
            all_ = count > 0;
            return;
        }
        const uint32_t index = facet::samples::parseCount("--animation", animation);
        if (index >= count)
            facet::fail(facet::ErrorCode::InvalidArgument, "--animation " + animation + ": " +
                                                               sceneName(file) + " has " +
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

// Lights the renderer by the named environment ("default", "none" or a file).
void applyEnvironment(facet::renderer::SceneRenderer& renderer, const std::string& environment,
                      const facet::renderer::IblSettings& ibl) {
    if (environment == "none") {
        renderer.clearEnvironment();
        return;
    }
    facet::renderer::Panorama panorama;
    if (environment == "default") {
        panorama = facet::renderer::defaultSky();
    } else {
        facet::renderer::PanoramaLoad loaded = facet::renderer::loadPanorama(environment);
        for (const std::string& w : loaded.warnings) facet::log(facet::LogLevel::Warning, w);
        panorama = std::move(loaded.panorama);
    }
    renderer.setEnvironment(panorama, ibl);
    std::printf("facet-viewer: environment %s (%ux%u) prefiltered in %.1f ms\n", panorama.name.c_str(),
                panorama.width, panorama.height, renderer.environmentPrefilterMs());
}

// The orbit camera's state: where it looks from, how far (1: the model fits), and where it was dragged.
struct Orbit {
    float yaw = 0.3f, pitch = 0.3f, zoom = 1.0f;
    glm::vec2 pan{0.0f}; // in view space, as a fraction of the framing distance
};

facet::renderer::View viewFor(const facet::renderer::Scene& scene, const facet::renderer::Bounds& framed,
                              int camera, float aspect, const Orbit& orbit) {
    if (camera >= 0) return facet::renderer::sceneCameraView(scene, camera, aspect);
    facet::renderer::View view =
        facet::renderer::fitBounds(framed, aspect, orbit.yaw, orbit.pitch, orbit.zoom);
    // Panning slides the camera in its own plane, by a share of its distance to the framed centre.
    const float distance = glm::length(framed.center() - view.position);
    view.view = glm::translate(glm::mat4(1.0f), -glm::vec3(orbit.pan * distance, 0.0f)) * view.view;
    view.position = glm::vec3(glm::inverse(view.view)[3]);
    return view;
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

// Everything the viewer shows and changes: the scene, how it is lit and seen, and the renderer drawing it.
struct Session {
    Options options;
    facet::renderer::Scene scene;
    std::unique_ptr<Playback> playback;
    facet::renderer::Bounds framed;
    Orbit orbit;
    bool paused = false;
    double animationSeconds = 0;

    // Back to the orbit camera, framing the model as it now stands (F, and the panel's button).
    void frameModel() {
        orbit = {};
        options.camera = -1;
        framed = playback->bounds(scene, animationSeconds);
    }

    // The flat ambient term stands in for an environment: unless --ambient set it, it follows the choice.
    void ambientFollowsEnvironment() {
        if (!options.ambientGiven)
            options.settings.ambient = glm::vec3(options.environment == "none" ? 0.08f : 0.0f);
    }

    explicit Session(Options o) : options(std::move(o)) {
        scene = loadScene(options.file, options.variant);
        playback = std::make_unique<Playback>(scene, options.animation, options.file);
        framed = playback->bounds(scene, options.time.value_or(0.0));
    }

    // Replaces the scene with `file`'s, framed anew; on an error the scene stays as it was and the error
    // propagates. A Playback animates the scene it was made with, so the loaded scene's, which checks its
    // animation and gives its bounds, is made again once the scene has moved into place.
    void load(const std::string& file) {
        facet::renderer::Scene loaded = loadScene(file, "");
        const facet::renderer::Bounds loadedBounds = Playback(loaded, "0", file).bounds(loaded, 0.0);
        scene = std::move(loaded);
        playback = std::make_unique<Playback>(scene, "0", file);
        framed = loadedBounds;
        options.file = file;
        options.animation = "0";
        options.variant.clear();
        options.camera = -1;
        orbit = {};
        animationSeconds = 0;
    }
};

#if FACET_VIEWER_HAS_UI
// The ImGui context of one run, alive from its construction to its destruction.
class ImGuiContext {
public:
    ImGuiContext() {
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr; // nothing written beside the user's files
        ImGui::StyleColorsDark();
    }
    ~ImGuiContext() { ImGui::DestroyContext(); }
    ImGuiContext(const ImGuiContext&) = delete;
    ImGuiContext& operator=(const ImGuiContext&) = delete;
};

// ImGui's GLFW backend on a window, for its input. GLFW's callbacks installed before it are chained: the
// viewer's own keep working.
class ImGuiGlfwInput {
public:
    explicit ImGuiGlfwInput(GLFWwindow* window) {
        if (!ImGui_ImplGlfw_InitForOther(window, true))
            facet::fail(facet::ErrorCode::BackendUnavailable,
                        "ImGui's GLFW backend cannot start on the window");
    }
    ~ImGuiGlfwInput() { ImGui_ImplGlfw_Shutdown(); }
    ImGuiGlfwInput(const ImGuiGlfwInput&) = delete;
    ImGuiGlfwInput& operator=(const ImGuiGlfwInput&) = delete;
};

// The ImGui context of one run, with GLFW's input when there is a window, and the renderer that draws it.
class Ui {
public:
    Ui(facet::Device& device, GLFWwindow* window) : renderer_(device) {
        if (window) input_.emplace(window);
    }

    // Starts a frame: from the window's size and input, or at `width` x `height` without one.
    void newFrame(uint32_t width, uint32_t height) {
        if (input_) {
            ImGui_ImplGlfw_NewFrame();
        } else {
            ImGuiIO& io = ImGui::GetIO();
            io.DisplaySize = ImVec2(float(width), float(height));
            io.DeltaTime = 1.0f / 60.0f;
        }
        ImGui::NewFrame();
    }
    // Ends the frame: what it shows is fixed, ready to draw.
    void endFrame() { ImGui::Render(); }
    // Draws the last frame endFrame() ended over `target` (again over another, for a screenshot).
    void draw(facet::CommandList& commands, facet::Texture& target) {
        renderer_.render(commands, target, *ImGui::GetDrawData());
    }
    bool wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
    bool wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

private:
    ImGuiContext context_; // first made, last gone
    facet::ui::ImGuiRenderer renderer_;
    std::optional<ImGuiGlfwInput> input_;
};

std::vector<std::string> environmentChoices(const Options& o) {
    std::vector<std::string> choices{"default", "none"};
    if (o.environment != "default" && o.environment != "none") choices.push_back(o.environment);
    return choices;
}

viewer::PanelState panelState(facet::Device& device, Session& session) {
    viewer::PanelState state;
    state.backend = facet::toString(session.options.backend);
    state.device = device.capabilities().deviceName;
    state.sceneName = sceneName(session.options.file);
    state.msaaCounts = device.capabilities().sampleCounts(facet::Format::RGBA16_FLOAT);
    state.framesInFlight = session.options.framesInFlight;
    state.settings = &session.options.settings;
    state.scene = &session.scene;
    state.camera = &session.options.camera;
    state.animation = &session.options.animation;
    state.paused = &session.paused;
    state.variant = &session.options.variant;
    state.environment = &session.options.environment;
    state.environments = environmentChoices(session.options);
    return state;
}

// Carries out what the panel asked for, but screenshots, which the frame loop takes.
void apply(const viewer::PanelActions& actions, Session& session, viewer::PanelState& state,
           facet::renderer::SceneRenderer& renderer) {
    try {
        if (actions.frameModel) session.frameModel();
        if (actions.animationChanged) {
            session.playback =
                std::make_unique<Playback>(session.scene, session.options.animation, session.options.file);
            session.framed = session.playback->bounds(session.scene, session.animationSeconds);
        }
        if (actions.variantChanged)
            facet::renderer::selectMaterialVariant(session.scene, session.options.variant);
        if (actions.environmentChanged) {
            applyEnvironment(renderer, session.options.environment, session.options.ibl);
            session.ambientFollowsEnvironment();
        }
    } catch (const facet::Error& e) {
        state.message = e.what();
        state.messageIsError = true;
    }
}
#endif

int runHeadless(Options o) {
    const auto launched = Clock::now();
    facet::Device device = facet::Device::create({.backend = o.backend});
    const double deviceMs = msSince(launched);
    const auto start = Clock::now();
    Session session(std::move(o));
    const Options& options = session.options;
    const double loadMs = msSince(start);
    const auto uploadStart = Clock::now();
    facet::renderer::SceneRenderer renderer(device);
    renderer.setScene(session.scene);
    const double uploadMs = msSince(uploadStart);
    // The whole of setEnvironment: the first call also makes the lighting's compute pipelines and BRDF table.
    const auto environmentStart = Clock::now();
    applyEnvironment(renderer, options.environment, options.ibl);
    const double environmentMs = msSince(environmentStart);
    const facet::DeviceStats beforeFrame = device.stats();
    facet::Texture target =
        device.createTexture({.format = facet::Format::RGBA8_SRGB,
                              .width = options.width,
                              .height = options.height,
                              .usage = facet::TextureUsage::RenderTarget | facet::TextureUsage::TransferSrc,
                              .name = "viewer output"});
    const facet::renderer::View view = viewFor(session.scene, session.framed, options.camera,
                                               float(options.width) / float(options.height), session.orbit);
    facet::CommandList commands = device.createCommandList("frame");
    facet::renderer::FrameStats stats;
    double frameMs = 0;
    for (int frame = 0; frame < std::max(options.frames, 1); ++frame) {
        const auto t = Clock::now();
        if (frame) commands.reset();
        stats = renderer.render(commands, target, view, options.settings);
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
#if FACET_VIEWER_HAS_UI
    if (options.ui) {
        // The panel over the picture (--ui): a few frames settle ImGui's layout first.
        Ui ui(device, nullptr);
        viewer::PanelState state = panelState(device, session);
        state.stats = stats;
        state.history.add(float(frameMs), 0.0f);
        viewer::ViewerPanel panel;
        for (int frame = 0; frame < 3; ++frame) {
            ui.newFrame(options.width, options.height);
            panel.draw(state);
            if (frame < 2) ImGui::EndFrame();
        }
        commands.reset();
        ui.endFrame();
        ui.draw(commands, target);
        device.submit(commands);
    }
#endif
    facet::writePng(options.out, target.read());
    std::printf("facet-viewer: %s, %s, %ux%u, MSAA %ux: load %.1f ms, frame %.2f ms, %u lights\n",
                sceneName(options.file).c_str(), facet::toString(options.backend), options.width,
                options.height, options.settings.msaa, loadMs + uploadMs, frameMs, stats.lights);
    printCounters(stats);
    std::printf("facet-viewer: wrote %s\n", std::filesystem::absolute(options.out).c_str());
    return 0;
}

// Input the viewer's own GLFW callbacks gather between frames.
struct WindowInput {
    Orbit* orbit = nullptr;
    bool redraw = true;               // something may have changed since the last frame
    std::vector<std::string> dropped; // files dropped onto the window
    bool frameModel = false, screenshot = false;
    bool uiWantsInput = false; // the panel has the mouse or the keyboard: no orbiting, no shortcuts
};

WindowInput& inputOf(GLFWwindow* window) {
    return *static_cast<WindowInput*>(glfwGetWindowUserPointer(window));
}

void installCallbacks(GLFWwindow* window, WindowInput& input) {
    glfwSetWindowUserPointer(window, &input);
    glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
        WindowInput& in = inputOf(w);
        if (!in.uiWantsInput)
            in.orbit->zoom = std::clamp(in.orbit->zoom * float(std::pow(0.9, dy)), 0.05f, 20.0f);
        in.redraw = true;
    });
    glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
        WindowInput& in = inputOf(w);
        in.redraw = true;
        if (action != GLFW_PRESS || in.uiWantsInput) return;
        if (key == GLFW_KEY_F) in.frameModel = true;
        if (key == GLFW_KEY_F12) in.screenshot = true;
    });
    glfwSetDropCallback(window, [](GLFWwindow* w, int count, const char** paths) {
        WindowInput& in = inputOf(w);
        for (int i = 0; i < count; ++i) in.dropped.emplace_back(paths[i]);
        in.redraw = true;
    });
    // Every other event may change what the panel shows: draw again.
    glfwSetCursorPosCallback(window, [](GLFWwindow* w, double, double) { inputOf(w).redraw = true; });
    glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int, int, int) { inputOf(w).redraw = true; });
    glfwSetCharCallback(window, [](GLFWwindow* w, unsigned) { inputOf(w).redraw = true; });
    glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int, int) { inputOf(w).redraw = true; });
    glfwSetWindowRefreshCallback(window, [](GLFWwindow* w) { inputOf(w).redraw = true; });
}

bool isGltf(const std::string& path) {
    const std::string extension = std::filesystem::path(path).extension().string();
    return extension == ".gltf" || extension == ".glb" || extension == ".GLTF" || extension == ".GLB";
}

int runWindowed(Options o) {
    facet::Window window(
        {.backend = o.backend, .width = o.width, .height = o.height, .title = "facet-viewer"});
    facet::Device device = facet::Device::create({.backend = o.backend, .window = window.handle()});
    const auto start = Clock::now();
    Session session(std::move(o));
    Options& options = session.options;
    facet::renderer::SceneRenderer renderer(device);
    renderer.setScene(session.scene);
    applyEnvironment(renderer, options.environment, options.ibl);
    std::printf("facet-viewer: loaded %s in %.1f ms\n", sceneName(options.file).c_str(), msSince(start));

    WindowInput input;
    input.orbit = &session.orbit;
    installCallbacks(window.handle(), input);
#if FACET_VIEWER_HAS_UI
    std::optional<Ui> ui;
    if (options.ui) ui.emplace(device, window.handle());
    viewer::PanelState state = panelState(device, session);
    viewer::ViewerPanel panel;
    int uiSettleFrames = 0; // ImGui needs a frame or two after an input to show its result
#endif
    facet::FramesInFlight frameLists(device, options.framesInFlight);
    std::vector<facet::GpuTimer> timers;
    const bool timed = device.capabilities().timestamps;
    for (uint32_t i = 0; timed && i < frameLists.count(); ++i)
        timers.push_back(device.createGpuTimer("frame"));
    std::vector<bool> timerUsed(frameLists.count(), false);
    int frames = 0, screenshots = 0;
    auto reportAt = Clock::now(), lastDraw = Clock::now();
    double lastCpuMs = 0, lastGpuMs = 0, lastTick = 0;
    facet::renderer::FrameStats lastStats;
    // On demand: with nothing changed the loop sleeps in the event queue and draws nothing (a playing
    // animation changes every frame). --frames N draws N frames back to back instead, and --seconds S quits
    // after S seconds.
    const auto launched = Clock::now();
    double x = 0, y = 0, lastX = 0, lastY = 0;
    bool dragging = false;
    int idleReported = 0;
    while (!window.shouldClose() && (options.frames == 0 || frames < options.frames)) {
        if (options.seconds > 0 && msSince(launched) > options.seconds * 1000.0) break;
        const bool animating = session.playback->playing() && !session.paused;
        if (animating) input.redraw = true;
#if FACET_VIEWER_HAS_UI
        if (uiSettleFrames > 0) input.redraw = true;
#endif
        if (frames >= 1 && !options.thenLoad.empty()) {
            input.dropped.push_back(std::exchange(options.thenLoad, {}));
            input.redraw = true;
        }
        if (options.frames == 0 && !input.redraw)
            window.waitEvents(0.25);
        else
            window.pollEvents();

        glfwGetCursorPos(window.handle(), &x, &y);
        const bool orbit =
            !input.uiWantsInput && glfwGetMouseButton(window.handle(), GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
        const bool pan = !input.uiWantsInput &&
                         (glfwGetMouseButton(window.handle(), GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
                          glfwGetMouseButton(window.handle(), GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS);
        if (orbit && dragging) {
            session.orbit.yaw -= float(x - lastX) * 0.01f;
            session.orbit.pitch = std::clamp(session.orbit.pitch + float(y - lastY) * 0.01f, -1.5f, 1.5f);
        }
        if (pan && dragging)
            session.orbit.pan += glm::vec2(float(x - lastX), float(lastY - y)) * 0.002f * session.orbit.zoom;
        dragging = orbit || pan;
        lastX = x, lastY = y;
        if (options.frames == 0 && !input.redraw) {
            if (frames != idleReported && msSince(lastDraw) > 1000) {
                std::printf("facet-viewer: idle after %d frames: nothing changed, nothing drawn\n", frames);
                std::fflush(stdout);
                idleReported = frames;
            }
            continue;
        }
        input.redraw = false;

        // A dropped model replaces the scene; one that fails to load leaves it, and the panel says why.
        for (const std::string& path : std::exchange(input.dropped, {})) {
            std::string problem;
            if (!isGltf(path)) {
                problem = path + ": not a .gltf or .glb file";
            } else {
                try {
                    session.load(path);
                    renderer.setScene(session.scene);
                    std::printf("facet-viewer: loaded %s\n", path.c_str());
                } catch (const facet::Error& e) {
                    problem = e.what();
                }
            }
            if (!problem.empty()) std::fprintf(stderr, "facet-viewer: %s\n", problem.c_str());
#if FACET_VIEWER_HAS_UI
            state.message = problem.empty() ? "loaded " + path : problem;
            state.messageIsError = !problem.empty();
            state.sceneName = sceneName(options.file);
#endif
        }
        if (std::exchange(input.frameModel, false)) session.frameModel();

        const auto t = Clock::now();
        // The animation's clock runs only while it plays: pausing holds it, and resuming goes on from there.
        const double now = msSince(launched) / 1000.0;
        if (animating) session.animationSeconds += now - lastTick;
        lastTick = now;
        facet::Texture& target = device.acquireSwapchainTexture();
        facet::CommandList& commands = frameLists.next();
        // This list's last frame has finished: its timer can be read.
        if (timed && timerUsed[frameLists.index()])
            lastGpuMs = timers[frameLists.index()].elapsedMilliseconds();
        bool screenshot = std::exchange(input.screenshot, false);
#if FACET_VIEWER_HAS_UI
        // The panel first: what it changes (settings, environment, animation, materials) is in place before
        // the frame records, so the frame shows it and no resource changes between recording and submitting.
        if (ui) {
            ui->newFrame(target.width(), target.height());
            state.stats = lastStats;
            state.history.add(float(lastCpuMs), float(lastGpuMs));
            const viewer::PanelActions actions = panel.draw(state);
            apply(actions, session, state, renderer);
            ui->endFrame();
            screenshot |= actions.screenshot;
            input.uiWantsInput = ui->wantsMouse() || ui->wantsKeyboard();
            uiSettleFrames = (actions.frameModel || actions.animationChanged || actions.variantChanged ||
                              actions.environmentChanged)
                                 ? 2
                                 : std::max(uiSettleFrames - 1, 0);
        }
#endif
        session.playback->apply(session.scene, session.animationSeconds);
        const facet::renderer::View view =
            viewFor(session.scene, session.framed, options.camera,
                    float(target.width()) / float(target.height()), session.orbit);
        if (timed) commands.beginTimer(timers[frameLists.index()]);
        const facet::renderer::FrameStats stats = renderer.render(commands, target, view, options.settings);
        lastStats = stats;
#if FACET_VIEWER_HAS_UI
        if (ui) ui->draw(commands, target);
#endif
        if (timed) {
            commands.endTimer(timers[frameLists.index()]);
            timerUsed[frameLists.index()] = true;
        }
        device.submit(commands);
        if (screenshot) {
            // The presented picture, drawn again into a texture that can be read back (with the panel). A
            // failure (a folder that cannot be written) is reported, and the viewer goes on.
            std::string result;
            bool failed = false;
            try {
                facet::Texture shot = device.createTexture(
                    {.format = facet::Format::RGBA8_SRGB,
                     .width = target.width(),
                     .height = target.height(),
                     .usage = facet::TextureUsage::RenderTarget | facet::TextureUsage::TransferSrc,
                     .name = "screenshot"});
                facet::CommandList shotCommands = device.createCommandList("screenshot");
                renderer.render(shotCommands, shot, view, options.settings);
#if FACET_VIEWER_HAS_UI
                if (ui) ui->draw(shotCommands, shot);
#endif
                device.submit(shotCommands);
                const std::string path = "facet-viewer-" + std::to_string(++screenshots) + ".png";
                facet::writePng(path, shot.read());
                result = "saved " + std::filesystem::absolute(path).string();
            } catch (const facet::Error& e) {
                result = std::string("screenshot: ") + e.what();
                failed = true;
            }
            std::fprintf(failed ? stderr : stdout, "facet-viewer: %s\n", result.c_str());
#if FACET_VIEWER_HAS_UI
            state.message = result;
            state.messageIsError = failed;
#endif
        }
        device.present();
        ++frames;
        lastCpuMs = msSince(t);
        if (msSince(reportAt) > 2000 || frames == 1) {
            std::printf("facet-viewer: frame %.2f ms\n", lastCpuMs);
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
        Options options = viewer::parseOptions(argc, argv);
        return options.headless ? runHeadless(std::move(options)) : runWindowed(std::move(options));
    } catch (const facet::Error& e) {
        std::fprintf(stderr, "facet-viewer: %s\n", e.what());
        return 1;
    }
}

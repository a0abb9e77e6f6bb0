#include "viewer_panel.hpp"

#include <algorithm>
#include <cfloat>
#include <cstdio>
#include <imgui.h>
#include <numeric>

namespace viewer {

namespace r = facet::renderer;

void FrameHistory::add(float cpuMs, float gpuMs) {
    cpu_[next_] = cpuMs;
    gpu_[next_] = gpuMs;
    next_ = (next_ + 1) % kFrames;
    count_ = std::min(count_ + 1, kFrames);
}

float FrameHistory::meanCpu() const {
    return count_ ? std::accumulate(cpu_.begin(), cpu_.end(), 0.0f) / float(count_) : 0.0f;
}

float FrameHistory::meanGpu() const {
    return count_ ? std::accumulate(gpu_.begin(), gpu_.end(), 0.0f) / float(count_) : 0.0f;
}

namespace {

// A combo box over `names`, choosing `current`; true when it changed.
bool choose(const char* label, int& current, const std::vector<std::string>& names) {
    bool changed = false;
    if (ImGui::BeginCombo(label, current >= 0 && current < int(names.size()) ? names[size_t(current)].c_str()
                                                                             : "")) {
        for (int i = 0; i < int(names.size()); ++i)
            if (ImGui::Selectable(names[size_t(i)].c_str(), i == current)) {
                changed = i != current;
                current = i;
            }
        ImGui::EndCombo();
    }
    return changed;
}

const char* alphaModeName(r::AlphaMode mode) {
    switch (mode) {
    case r::AlphaMode::Opaque:
        return "opaque";
    case r::AlphaMode::Mask:
        return "mask";
    case r::AlphaMode::Blend:
        return "blend";
    }
    return "?";
}

void counterRow(const char* name, uint64_t value) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextUnformatted(name);
    ImGui::TableSetColumnIndex(1);
    ImGui::Text("%llu", static_cast<unsigned long long>(value));
}

} // namespace

PanelActions ViewerPanel::draw(PanelState& state) {
    PanelActions actions;
    r::RenderSettings& settings = *state.settings;
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(340, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("facet-viewer");
    ImGui::Text("%s on %s", state.backend.c_str(), state.device.c_str());
    ImGui::TextWrapped("%s", state.sceneName.c_str());
    if (!state.message.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, state.messageIsError ? ImVec4(1.0f, 0.45f, 0.4f, 1)
                                                                  : ImVec4(0.6f, 0.9f, 0.6f, 1));
        ImGui::TextWrapped("%s", state.message.c_str());
        ImGui::PopStyleColor();
    }
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("drop a .gltf or .glb to load it; F frames the model, F12 saves a screenshot");
    ImGui::PopStyleColor();

    if (ImGui::CollapsingHeader("Frame time", ImGuiTreeNodeFlags_DefaultOpen)) {
        const int count = static_cast<int>(FrameHistory::kFrames);
        char overlay[64];
        std::snprintf(overlay, sizeof overlay, "CPU %.2f ms", state.history.meanCpu());
        ImGui::PlotLines("##cpu", state.history.cpu(), count, state.history.offset(), overlay, 0.0f, FLT_MAX,
                         ImVec2(-1, 40));
        std::snprintf(overlay, sizeof overlay, "GPU %.2f ms", state.history.meanGpu());
        ImGui::PlotLines("##gpu", state.history.gpu(), count, state.history.offset(), overlay, 0.0f, FLT_MAX,
                         ImVec2(-1, 40));
        ImGui::Text("%u frames in flight", state.framesInFlight);
    }

    if (ImGui::CollapsingHeader("Rendering", ImGuiTreeNodeFlags_DefaultOpen)) {
        std::vector<std::string> msaaNames;
        int msaa = 0;
        for (size_t i = 0; i < state.msaaCounts.size(); ++i) {
            msaaNames.push_back(std::to_string(state.msaaCounts[i]) + "x");
            if (state.msaaCounts[i] == settings.msaa) msaa = int(i);
        }
        if (choose("MSAA", msaa, msaaNames)) settings.msaa = state.msaaCounts[size_t(msaa)];
        int toneMapper = static_cast<int>(settings.toneMapper);
        if (choose("tone mapper", toneMapper, {"none", "Khronos PBR Neutral", "ACES"}))
            settings.toneMapper = static_cast<r::ToneMapper>(toneMapper);
        ImGui::SliderFloat("exposure", &settings.exposure, 0.05f, 8.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
        int environment = 0;
        for (size_t i = 0; i < state.environments.size(); ++i)
            if (state.environments[i] == *state.environment) environment = int(i);
        if (choose("environment", environment, state.environments)) {
            *state.environment = state.environments[size_t(environment)];
            actions.environmentChanged = true;
        }
        if (*state.environment != "none") {
            ImGui::SliderFloat("intensity", &settings.environmentIntensity, 0.0f, 4.0f);
            ImGui::SliderFloat("rotation", &settings.environmentRotation, -180.0f, 180.0f, "%.0f deg");
            int background = static_cast<int>(settings.background);
            if (choose("background", background, {"environment", "blurred", "colour"}))
                settings.background = static_cast<r::Background>(background);
        }
        ImGui::Checkbox("shadows", &settings.shadows);
        if (settings.shadows) {
            int cascades = int(settings.shadow.cascades), radius = int(settings.shadow.filterRadius);
            if (ImGui::SliderInt("cascades", &cascades, 1, 4)) settings.shadow.cascades = uint32_t(cascades);
            if (ImGui::SliderInt("PCF radius", &radius, 0, 4))
                settings.shadow.filterRadius = uint32_t(radius);
            ImGui::Checkbox("show cascades", &settings.shadow.showCascades);
        }
    }

    if (ImGui::CollapsingHeader("Camera")) {
        if (ImGui::RadioButton("orbit (drag, wheel)", *state.camera < 0)) *state.camera = -1;
        for (size_t i = 0; i < state.scene->cameras.size(); ++i) {
            const std::string& name = state.scene->cameras[i].name;
            const std::string label =
                (name.empty() ? "camera " + std::to_string(i) : name) + "##camera" + std::to_string(i);
            if (ImGui::RadioButton(label.c_str(), *state.camera == int(i))) *state.camera = int(i);
        }
        if (ImGui::Button("frame the model (F)")) actions.frameModel = true;
        ImGui::SameLine();
        if (ImGui::Button("screenshot (F12)")) actions.screenshot = true;
    }

    if (!state.scene->animations.empty() && ImGui::CollapsingHeader("Animation")) {
        std::vector<std::string> names{"none", "all"};
        int current = *state.animation == "none"  ? 0
                      : *state.animation == "all" ? 1
                                                  : 2 + std::stoi(*state.animation);
        for (size_t i = 0; i < state.scene->animations.size(); ++i) {
            const std::string& name = state.scene->animations[i].name;
            names.push_back(name.empty() ? "animation " + std::to_string(i) : name);
        }
        if (choose("animation", current, names)) {
            *state.animation = current == 0 ? "none" : current == 1 ? "all" : std::to_string(current - 2);
            actions.animationChanged = true;
        }
        ImGui::Checkbox("paused", state.paused);
    }

    if (!state.scene->materialVariants.empty() && ImGui::CollapsingHeader("Material variant")) {
        std::vector<std::string> names{"(the file's own)"};
        int current = 0;
        for (size_t i = 0; i < state.scene->materialVariants.size(); ++i) {
            names.push_back(state.scene->materialVariants[i]);
            if (state.scene->materialVariants[i] == *state.variant) current = int(i + 1);
        }
        if (choose("variant", current, names)) {
            *state.variant = current == 0 ? "" : names[size_t(current)];
            actions.variantChanged = true;
        }
    }

    if (ImGui::CollapsingHeader("Skipped work")) {
        const r::FrameStats& s = state.stats;
        if (ImGui::BeginTable("counters", 2, ImGuiTableFlags_RowBg)) {
            counterRow("primitives submitted", s.submitted);
            counterRow("culled", s.culled);
            counterRow("GPU-culled", s.gpuCulled);
            counterRow("instances drawn", s.instances);
            counterRow("draw calls", s.draws);
            counterRow("binds requested", s.bindsRequested);
            counterRow("binds issued", s.bindsIssued);
            counterRow("bytes uploaded", s.bytesUploaded);
            counterRow("passes", s.passes);
            counterRow("shadow layers", s.shadowLayers);
            counterRow("shadow layers kept", s.shadowLayersKept);
            counterRow("shadow draws", s.shadowDraws);
            counterRow("deformed instances", s.deformed);
            counterRow("lights", s.lights);
            ImGui::EndTable();
        }
    }

    if (ImGui::CollapsingHeader("Scene")) {
        ImGui::Text("%zu nodes, %zu meshes, %zu materials, %zu lights", state.scene->nodes.size(),
                    state.scene->meshes.size(), state.scene->materials.size(), state.scene->lights.size());
        if (ImGui::BeginChild("tree", ImVec2(0, 160), true)) {
            for (int root : state.scene->roots) sceneTree(state, root);
        }
        ImGui::EndChild();
        materialInspector(state);
    }
    ImGui::End();
    return actions;
}

void ViewerPanel::sceneTree(PanelState& state, int node) {
    const r::Node& n = state.scene->nodes[size_t(node)];
    std::string label = n.name.empty() ? "node " + std::to_string(node) : n.name;
    if (n.mesh >= 0) label += "  [mesh]";
    if (n.light >= 0) label += "  [light]";
    if (n.camera >= 0) label += "  [camera]";
    ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_SpanAvailWidth;
    if (n.children.empty()) flags |= ImGuiTreeNodeFlags_Leaf;
    if (node == selectedNode_) flags |= ImGuiTreeNodeFlags_Selected;
    const bool open =
        ImGui::TreeNodeEx(reinterpret_cast<void*>(static_cast<intptr_t>(node)), flags, "%s", label.c_str());
    if (ImGui::IsItemClicked()) selectedNode_ = node;
    if (open) {
        for (int child : n.children) sceneTree(state, child);
        ImGui::TreePop();
    }
}

void ViewerPanel::materialInspector(PanelState& state) {
    r::Scene& scene = *state.scene;
    if (selectedNode_ < 0 || size_t(selectedNode_) >= scene.nodes.size()) {
        ImGui::TextDisabled("select a node to inspect its materials");
        return;
    }
    const r::Node& node = scene.nodes[size_t(selectedNode_)];
    if (node.mesh < 0) {
        ImGui::TextDisabled("this node has no mesh");
        return;
    }
    const r::Mesh& mesh = scene.meshes[size_t(node.mesh)];
    bool edited = false;
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
        const int index = mesh.primitives[p].material;
        ImGui::PushID(int(p));
        if (index < 0) {
            ImGui::Text("primitive %zu: the default material", p);
            ImGui::PopID();
            continue;
        }
        r::Material& m = scene.materials[size_t(index)];
        ImGui::Separator();
        ImGui::Text("primitive %zu: %s", p,
                    m.name.empty() ? ("material " + std::to_string(index)).c_str() : m.name.c_str());
        ImGui::Text("%s, %s%s, %zu vertices", m.type.c_str(), alphaModeName(m.alphaMode),
                    m.doubleSided ? ", double-sided" : "", mesh.primitives[p].positions.size());
        edited |= ImGui::ColorEdit4("base colour", &m.baseColorFactor.r);
        edited |= ImGui::SliderFloat("metallic", &m.metallicFactor, 0.0f, 1.0f);
        edited |= ImGui::SliderFloat("roughness", &m.roughnessFactor, 0.0f, 1.0f);
        edited |= ImGui::ColorEdit3("emissive", &m.emissiveFactor.r);
        const std::pair<const char*, const r::TextureRef*> maps[] = {
            {"base colour", &m.baseColor},
            {"metallic-roughness", &m.metallicRoughness},
            {"normal", &m.normal},
            {"occlusion", &m.occlusion},
            {"emissive", &m.emissive}};
        std::string present;
        for (const auto& [name, ref] : maps)
            if (ref->texture >= 0) present += (present.empty() ? "" : ", ") + std::string(name);
        ImGui::TextWrapped("maps: %s", present.empty() ? "none" : present.c_str());
        if (m.clearcoatFactor > 0)
            ImGui::Text("clear coat %.2f, roughness %.2f", m.clearcoatFactor, m.clearcoatRoughnessFactor);
        if (m.sheenColorFactor != glm::vec3(0)) ImGui::Text("sheen, roughness %.2f", m.sheenRoughnessFactor);
        if (m.transmissionFactor > 0)
            ImGui::Text("transmission %.2f, thickness %.2f", m.transmissionFactor, m.thicknessFactor);
        if (m.customDielectric()) ImGui::Text("ior %.2f, specular %.2f", m.ior, m.specularFactor);
        ImGui::PopID();
    }
    if (edited) scene.touch();
}

} // namespace viewer

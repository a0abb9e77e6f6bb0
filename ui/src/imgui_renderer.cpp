#include "facet/ui/imgui_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <imgui.h>
#include <vector>

namespace facet::ui {

namespace {

static_assert(sizeof(ImDrawIdx) == 2, "ImGuiRenderer draws 16-bit ImGui indices (ImDrawIdx's default)");

// The Frame push constants of imgui.glsl.
struct FrameConstants {
    float scale[2];
    float translate[2];
};

bool encodesOrIsLinear(Format format) {
    const FormatInfo& info = formatInfo(format);
    return info.isSrgb || info.isFloat;
}

// Grows `buffer` to hold `bytes`, doubling so that a growing UI reallocates rarely.
void reserve(Device& device, Buffer& buffer, uint64_t bytes, BufferUsage usage, const char* name) {
    if (buffer.valid() && buffer.desc().size >= bytes) return;
    const uint64_t size = std::max<uint64_t>(bytes, buffer.valid() ? 2 * buffer.desc().size : 64 * 1024);
    buffer = device.createBuffer({size, usage, name});
}

} // namespace

ImGuiRenderer::ImGuiRenderer(Device& device, const std::filesystem::path& shaderDir)
    : device_(device), shaderDir_(shaderDir) {
    if (!ImGui::GetCurrentContext())
        fail(ErrorCode::InvalidUsage, "ImGuiRenderer: create an ImGui context (ImGui::CreateContext) first");
    ImGuiIO& io = ImGui::GetIO();
    unsigned char* pixels = nullptr;
    int width = 0, height = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
    fontAtlas_ = device.createTexture({.format = Format::RGBA8_UNORM,
                                       .width = static_cast<uint32_t>(width),
                                       .height = static_cast<uint32_t>(height),
                                       .name = "imgui font atlas"});
    fontAtlas_.upload(pixels, uint64_t(width) * uint64_t(height) * 4);
    io.Fonts->SetTexID(textureId(fontAtlas_));
    sampler_ = device.createSampler({.mipFilter = MipFilter::None,
                                     .wrapU = WrapMode::ClampToEdge,
                                     .wrapV = WrapMode::ClampToEdge,
                                     .name = "imgui sampler"});
    io.BackendRendererName = "facet";
    // Draw commands may start anywhere in the vertex buffer: large meshes need no 16-bit index rebasing.
    io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
}

ImGuiRenderer::~ImGuiRenderer() {
    if (!ImGui::GetCurrentContext()) return;
    ImGuiIO& io = ImGui::GetIO();
    if (io.Fonts->TexID == textureId(fontAtlas_)) io.Fonts->SetTexID(nullptr);
    io.BackendRendererName = nullptr;
    io.BackendFlags &= ~ImGuiBackendFlags_RendererHasVtxOffset;
}

const GraphicsPipeline& ImGuiRenderer::pipelineFor(Format format) {
    if (const auto found = pipelines_.find(format); found != pipelines_.end()) return found->second;
    std::vector<ShaderDefine> variant;
    if (encodesOrIsLinear(format)) variant.push_back({"LINEAR_TARGET"});
    const Shader shader = device_.loadShader(shaderDir_ / "imgui.glsl", variant);
    GraphicsPipelineDesc pipeline;
    pipeline.shader = &shader;
    pipeline.vertexLayout.buffers = {{sizeof(ImDrawVert), false}};
    pipeline.vertexLayout.attributes = {
        {0, 0, VertexFormat::Float2, static_cast<uint32_t>(offsetof(ImDrawVert, pos))},
        {1, 0, VertexFormat::Float2, static_cast<uint32_t>(offsetof(ImDrawVert, uv))},
        {2, 0, VertexFormat::UByte4Norm, static_cast<uint32_t>(offsetof(ImDrawVert, col))}};
    pipeline.colorFormats = {format};
    pipeline.blend = {BlendState::alpha()};
    pipeline.name = "imgui " + std::string(toString(format));
    return pipelines_.emplace(format, device_.createGraphicsPipeline(pipeline)).first->second;
}

void* ImGuiRenderer::textureId(const Texture& texture) {
    return const_cast<Texture*>(&texture);
}

void ImGuiRenderer::render(CommandList& commands, Texture& target, const ImDrawData& data) {
    stats_ = {};
    const float fbWidth = data.DisplaySize.x * data.FramebufferScale.x;
    const float fbHeight = data.DisplaySize.y * data.FramebufferScale.y;
    if (fbWidth <= 0 || fbHeight <= 0) return;
    if (std::lround(fbWidth) != long(target.width()) || std::lround(fbHeight) != long(target.height()))
        fail(ErrorCode::InvalidArgument,
             "ImGuiRenderer: target '" + target.desc().name + "' is " + std::to_string(target.width()) + "x" +
                 std::to_string(target.height()) + ", ImGui's display " +
                 std::to_string(std::lround(fbWidth)) + "x" + std::to_string(std::lround(fbHeight)));
    // Made (and its shader compiled) before the pass begins, so that a failure leaves no pass open.
    const GraphicsPipeline& pipeline = pipelineFor(target.format());

    // Every list's vertices and indices, one after another, in one buffer each.
    const auto vertexCount = static_cast<uint64_t>(data.TotalVtxCount);
    const auto indexCount = static_cast<uint64_t>(data.TotalIdxCount);
    if (vertexCount > 0) {
        reserve(device_, vertices_, vertexCount * sizeof(ImDrawVert), BufferUsage::Vertex, "imgui vertices");
        reserve(device_, indices_, indexCount * sizeof(ImDrawIdx), BufferUsage::Index, "imgui indices");
        uint64_t vertexBytes = 0, indexBytes = 0;
        for (int n = 0; n < data.CmdListsCount; ++n) {
            const ImDrawList& list = *data.CmdLists[n];
            const uint64_t v = uint64_t(list.VtxBuffer.Size) * sizeof(ImDrawVert);
            const uint64_t i = uint64_t(list.IdxBuffer.Size) * sizeof(ImDrawIdx);
            if (v > 0) vertices_.upload(list.VtxBuffer.Data, v, vertexBytes);
            if (i > 0) indices_.upload(list.IdxBuffer.Data, i, indexBytes);
            vertexBytes += v;
            indexBytes += i;
        }
    }

    RenderPassDesc pass;
    pass.colors.push_back({.texture = &target, .load = LoadOp::Load});
    pass.label = "imgui";
    commands.beginRenderPass(pass);
    const uint32_t width = target.width(), height = target.height();
    auto resetState = [&] {
        commands.bindPipeline(pipeline);
        commands.setViewport({0, 0, float(width), float(height)});
        const float scaleX = 2.0f / data.DisplaySize.x, scaleY = 2.0f / data.DisplaySize.y;
        commands.pushConstants(FrameConstants{
            {scaleX, scaleY}, {-1.0f - data.DisplayPos.x * scaleX, -1.0f - data.DisplayPos.y * scaleY}});
        if (vertexCount > 0) {
            commands.bindVertexBuffer(0, vertices_);
            commands.bindIndexBuffer(indices_, IndexType::UInt16);
        }
    };
    resetState();

    uint32_t listVertexStart = 0, listIndexStart = 0;
    for (int n = 0; n < data.CmdListsCount; ++n) {
        const ImDrawList& list = *data.CmdLists[n];
        for (const ImDrawCmd& command : list.CmdBuffer) {
            if (command.UserCallback) {
                if (command.UserCallback == ImDrawCallback_ResetRenderState)
                    resetState();
                else
                    command.UserCallback(&list, &command);
                continue;
            }
            // The clip rectangle in the target's pixels, inside the target.
            const float x0 =
                std::max((command.ClipRect.x - data.DisplayPos.x) * data.FramebufferScale.x, 0.0f);
            const float y0 =
                std::max((command.ClipRect.y - data.DisplayPos.y) * data.FramebufferScale.y, 0.0f);
            const float x1 =
                std::min((command.ClipRect.z - data.DisplayPos.x) * data.FramebufferScale.x, float(width));
            const float y1 =
                std::min((command.ClipRect.w - data.DisplayPos.y) * data.FramebufferScale.y, float(height));
            if (x1 <= x0 || y1 <= y0 || command.ElemCount == 0) {
                ++stats_.clippedAway;
                continue;
            }
            const auto left = static_cast<int32_t>(std::floor(x0)),
                       top = static_cast<int32_t>(std::floor(y0));
            commands.setScissor({left, top, static_cast<uint32_t>(std::ceil(x1)) - uint32_t(left),
                                 static_cast<uint32_t>(std::ceil(y1)) - uint32_t(top)});
            const auto* texture = static_cast<const Texture*>(command.TextureId);
            if (!texture) fail(ErrorCode::InvalidArgument, "ImGuiRenderer: a draw command has no texture");
            commands.bindTexture("uiTexture", *texture, sampler_);
            commands.drawIndexed(command.ElemCount, 1, listIndexStart + command.IdxOffset,
                                 static_cast<int32_t>(listVertexStart + command.VtxOffset));
            ++stats_.drawCalls;
        }
        listVertexStart += static_cast<uint32_t>(list.VtxBuffer.Size);
        listIndexStart += static_cast<uint32_t>(list.IdxBuffer.Size);
    }
    commands.endRenderPass();
    stats_.vertices = static_cast<uint32_t>(vertexCount);
    stats_.indices = static_cast<uint32_t>(indexCount);
}

} // namespace facet::ui

// Every command a backend's command list receives, already checked by facet::CommandList: the one list that
// declares the backend interface (CommandListObject's pure virtuals) and each backend's overrides.
//
//   #define FACET_COMMAND(name, parameters) ...
//   #include "facet/detail/commands.inc"
//
// The file undefines FACET_COMMAND at its end. Adding a command: docs/architecture.md, "Adding a command".

// Recording
FACET_COMMAND(reset, ())
FACET_COMMAND(barrier, (const detail::Barrier& barrier))

// Render passes and dynamic state
FACET_COMMAND(beginRenderPass, (const RenderPassDesc& pass))
FACET_COMMAND(endRenderPass, ())
FACET_COMMAND(setViewport, (const Viewport& viewport))
FACET_COMMAND(setScissor, (const Rect& scissor))
FACET_COMMAND(setStencilReference, (uint32_t reference))

// Pipelines and bindings
FACET_COMMAND(bindPipeline, (const detail::PipelineObject& pipeline))
FACET_COMMAND(bindComputePipeline, (const detail::ComputePipelineObject& pipeline))
FACET_COMMAND(bindVertexBuffer, (uint32_t slot, const detail::BufferObject& buffer, uint64_t offset))
FACET_COMMAND(bindIndexBuffer, (const detail::BufferObject& buffer, IndexType type, uint64_t offset))
FACET_COMMAND(bindUniformBuffer, (uint32_t set, uint32_t binding, const detail::BufferObject& buffer,
                                  uint64_t offset, uint64_t size))
FACET_COMMAND(bindStorageBuffer, (uint32_t set, uint32_t binding, const detail::BufferObject& buffer,
                                  uint64_t offset, uint64_t size))
FACET_COMMAND(bindTexture, (uint32_t set, uint32_t binding, const detail::TextureObject& texture,
                            const detail::SamplerObject& sampler))
FACET_COMMAND(bindStorageTexture, (uint32_t set, uint32_t binding, const detail::TextureObject& texture,
                                   uint32_t mip))
FACET_COMMAND(pushConstants, (const void* data, uint32_t size, uint32_t offset))

// Work
FACET_COMMAND(draw, (uint32_t vertexCount, uint32_t instanceCount, uint32_t firstVertex, uint32_t firstInstance))
FACET_COMMAND(drawIndexed, (uint32_t indexCount, uint32_t instanceCount, uint32_t firstIndex,
                            int32_t vertexOffset, uint32_t firstInstance))
FACET_COMMAND(drawIndirect, (const detail::IndirectDraw& draw))
FACET_COMMAND(dispatch, (uint32_t x, uint32_t y, uint32_t z))
FACET_COMMAND(dispatchIndirect, (const detail::BufferObject& arguments, uint64_t offset))

// Transfers
FACET_COMMAND(copyBuffer, (const detail::BufferObject& src, uint64_t srcOffset, detail::BufferObject& dst,
                           uint64_t dstOffset, uint64_t size))
FACET_COMMAND(copyBufferToTexture, (const detail::BufferObject& src, uint64_t srcOffset,
                                    detail::TextureObject& dst, uint32_t mip, uint32_t layer))
FACET_COMMAND(copyTextureToBuffer, (const detail::TextureObject& src, uint32_t mip, uint32_t layer,
                                    detail::BufferObject& dst, uint64_t dstOffset))
FACET_COMMAND(copyTexture, (const detail::TextureObject& src, uint32_t srcMip, uint32_t srcLayer,
                            detail::TextureObject& dst, uint32_t dstMip, uint32_t dstLayer))
FACET_COMMAND(fillBuffer, (detail::BufferObject& buffer, uint64_t offset, uint64_t size, uint32_t value))
FACET_COMMAND(clearTexture, (detail::TextureObject& texture, const std::array<float, 4>& value, uint32_t mip,
                             uint32_t layer))
FACET_COMMAND(generateMips, (detail::TextureObject& texture))

// Timing and debugging
FACET_COMMAND(beginTimer, (detail::GpuTimerObject& timer))
FACET_COMMAND(endTimer, (detail::GpuTimerObject& timer))
FACET_COMMAND(pushDebugGroup, (const std::string& label))
FACET_COMMAND(popDebugGroup, ())
FACET_COMMAND(insertDebugLabel, (const std::string& label))

#undef FACET_COMMAND
